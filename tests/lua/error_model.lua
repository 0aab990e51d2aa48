-- A script that loads a model with an error: the message must carry the
-- model's file:line:col, the line and a caret, then the script's traceback.
local here = arg[0]:match("^(.*/)") or "./"
local function open_it()
    return whirl.load(here .. "../check/bad/103-spectrum-window-misspelt.rotor")
end
open_it()
