-- m:events{...}: a fault scenario's timeline from a script means what the
-- language's `events` block means (docs/lua.md).  models/blade_off.rotor
-- declares its blade-off in the file; the same model without the block,
-- given the same event from Lua, must give the same rows bit for bit, and
-- the split step (0.30001 s lies between two 20 us steps) is counted the same.
local failures = 0
local function check(cond, what)
    if not cond then
        failures = failures + 1
        io.stderr:write("check failed: " .. what .. "\n")
    end
end

local src, out = arg[1], arg[2]
local declared = whirl.load(src)
local want = declared:transient{duration = 0.32, step = 2e-5, record = {"JR.C", "R1"}, quiet = true}

-- the model without its events block
local text = declared:text():gsub("\nevents %b{}", "\n")
check(not text:find("events {", 1, true), "the events block is removed")
local plain = out .. "/blade_off_plain.rotor"
local f = assert(io.open(plain, "w"))
f:write(text)
f:close()

local m = whirl.load(plain)
local before = m:transient{duration = 0.32, step = 2e-5, record = {"JR.C", "R1"}, quiet = true}
m:events{{at = 0.30001, set = "JR.unbalance", to = "2000 g*mm", angle = "90 deg"}}
local got = m:transient{duration = 0.32, step = 2e-5, record = {"JR.C", "R1"}, quiet = true}
check(#got["t"] == #want["t"], "as many rows")
local same, differs = true, false
for _, c in ipairs({"JR.C.x", "JR.C.y", "JR.C.vx", "JR.C.vy", "R1.fn"}) do
    for i = 1, #want["t"] do
        if got[c][i] ~= want[c][i] then same = false end
        if got[c][i] ~= before[c][i] then differs = true end
    end
end
check(same, "the scripted event gives the declared one's rows, bit for bit")
check(differs, "the event changes the response")

-- m:run runs the scripted timeline too (the declared 0.6 s transient)
local dir = m:run("transient", {out = out .. "/blade-run", quiet = true})
local js = assert(io.open(dir .. "/transient/transient.json")):read("a")
check(js:find('"events_run": 1', 1, true) and js:find('"split_steps": 1', 1, true),
      "m:run counts the events")

-- a ramp from numbers in SI: the clearance closes to 20 um over 5 ms, and the
-- rub takes a force after the blade-off that it did not take before
m:events{{at = 0.30001, set = "JR.unbalance", to = 2e-3, angle = "90 deg"},
         {at = 0.301, ramp = "R1.clearance", to = 20e-6, over = 0.005}}
local closed = m:transient{duration = 0.32, step = 2e-5, record = {"JR.C", "R1"}, quiet = true}
local fmax_open, fmax_closed = 0, 0
for i = 1, #want["t"] do
    if want["t"][i] < 0.3055 then fmax_open = math.max(fmax_open, want["R1.fn"][i]) end
    if closed["t"][i] < 0.3055 then fmax_closed = math.max(fmax_closed, closed["R1.fn"][i]) end
end
check(fmax_open == 0 and fmax_closed > 0, "the closed clearance is touched earlier: " ..
      fmax_open .. ", " .. fmax_closed)

-- a wrong event raises at m:events with the checker's message, and keeps the timeline
local ok, msg = pcall(m.events, m, {{at = 0.8, set = "R1.clearance", to = "50 um"}})
check(not ok and tostring(msg):find("not within any transient", 1, true), "late event: " .. tostring(msg))
ok, msg = pcall(m.events, m, {{at = 0.1, set = "R1.clearence", to = "50 um"}})
check(not ok and tostring(msg):find("no field 'clearence'", 1, true), "misspelt field: " .. tostring(msg))
local again = m:transient{duration = 0.32, step = 2e-5, record = {"JR.C", "R1"}, quiet = true}
check(again["JR.C.x"][#again["t"]] == closed["JR.C.x"][#closed["t"]], "the timeline was kept")

-- a conditional event from Lua means the same as `when` in the file
local wtext = text .. "\nevents {\n    at 0.30001 s { set JR.unbalance to 2000 g*mm at 90 deg; }\n" ..
    "    when R1.penetration above 1 um { set R1.friction to 0.3; }\n}\n"
local wpath = out .. "/blade_off_when.rotor"
f = assert(io.open(wpath, "w"))
f:write(wtext)
f:close()
local wfile = whirl.load(wpath):transient{duration = 0.32, step = 2e-5, record = {"JR.C", "R1"},
                                          quiet = true}
m:events{{at = 0.30001, set = "JR.unbalance", to = "2000 g*mm", angle = "90 deg"},
         {when = "R1.penetration", above = 1e-6, set = "R1.friction", to = 0.3}}
local wlua = m:transient{duration = 0.32, step = 2e-5, record = {"JR.C", "R1"}, quiet = true}
local wsame, wdiff = true, false
for i = 1, #wfile["t"] do
    if wlua["R1.ft"][i] ~= wfile["R1.ft"][i] or wlua["JR.C.x"][i] ~= wfile["JR.C.x"][i] then
        wsame = false
    end
    if wlua["R1.ft"][i] ~= want["R1.ft"][i] then wdiff = true end
end
check(wsame, "a scripted 'when' gives the file's rows, bit for bit")
check(wdiff, "the trigger changes the friction force")
ok, msg = pcall(m.events, m, {{when = "R1.penetration", set = "R1.friction", to = 0.3}})
check(not ok and tostring(msg):find("needs 'above' or 'below'", 1, true), "when without a limit: " ..
      tostring(msg))

-- m:events{} removes the timeline
m:events{}
local none = m:transient{duration = 0.32, step = 2e-5, record = {"JR.C", "R1"}, quiet = true}
check(none["JR.C.x"][#none["t"]] == before["JR.C.x"][#before["t"]], "m:events{} removes the timeline")

-- re-armed triggers from a script mean the file's (tests/codegen/events_rearm.rotor):
-- the same rows and the same number of fires
local rearm_file = arg[0]:gsub("lua/test_events%.lua$", "codegen/events_rearm.rotor")
local declared_rearm = whirl.load(rearm_file)
local rtext = declared_rearm:text():gsub("\nevents %b{}", "\n")
local rplain = out .. "/rearm_plain.rotor"
f = assert(io.open(rplain, "w"))
f:write(rtext)
f:close()
local rm = whirl.load(rplain)
rm:events{{when = "R1.penetration", above = "5 um", rearm = "1 um", set = "R1.friction", to = 0.3},
          {when = "R1.penetration", below = "2 um", rearm = 4e-6, set = "R1.friction", to = 0.1}}
local ropts = {duration = 0.15, step = 2e-5, record = {"JR.C", "R1"}, quiet = true}
local rwant = declared_rearm:transient(ropts)
local rgot = rm:transient(ropts)
local rsame = #rgot["t"] == #rwant["t"]
for i = 1, #rwant["t"] do
    if rgot["R1.ft"][i] ~= rwant["R1.ft"][i] or rgot["JR.C.x"][i] ~= rwant["JR.C.x"][i] then
        rsame = false
    end
end
check(rsame, "scripted re-armed triggers give the file's rows, bit for bit")
local rdir = rm:run("transient", {out = out .. "/rearm-run", quiet = true})
local rjs = assert(io.open(rdir .. "/transient/transient.json")):read("a")
check(rjs:find('"triggers_fired": 7', 1, true), "the re-armed triggers fire 7 times")

-- elements switched from a script mean the file's (tests/codegen/events_switch.rotor)
local switch_file = arg[0]:gsub("lua/test_events%.lua$", "codegen/events_switch.rotor")
local declared_switch = whirl.load(switch_file)
local stext = declared_switch:text():gsub("\nevents %b{}", "\n")
local splain = out .. "/switch_plain.rotor"
f = assert(io.open(splain, "w"))
f:write(stext)
f:close()
local sm = whirl.load(splain)
sm:events{{at = 0.000005, disable = "R1"}, {at = "0.1000025 s", enable = "R1"},
          {at = 0.15, enable = "BC"}, {when = "R1.fn", above = "2 N", disable = "BC"},
          {when = "R1.penetration", above = "3 um", rearm = "1 um", set = "R1.friction", to = 0.2},
          {when = "R1.penetration", below = "0.5 um", rearm = "2 um", set = "R1.friction",
           to = 0.1}}
local sopts = {duration = 0.2, step = 1e-5, record = {"JR.C", "R1"}, quiet = true}
local swant, sgot = declared_switch:transient(sopts), sm:transient(sopts)
local ssame = #sgot["t"] == #swant["t"]
for i = 1, #swant["t"] do
    if sgot["R1.fn"][i] ~= swant["R1.fn"][i] or sgot["JR.C.x"][i] ~= swant["JR.C.x"][i] then
        ssame = false
    end
end
check(ssame, "scripted disable/enable give the file's rows, bit for bit")

print(string.format("test_events.lua: %d failed", failures))
os.exit(failures == 0 and 0 or 1)
