# The axial-rub report's time figure (docs/validation/figures/axial-rub-time.png):
# whirl plot's `time` script restyled for the axial signals, which its
# figure leaves out (it draws x, y and the lateral forces).  Run in the
# scenario's OUT/transient/plots/:  gnuplot .../figure-time.gp
set terminal pngcairo size 1000,640 font 'Sans,10'
set output 'axial-rub-time.png'
set datafile separator ','
set termoption noenhanced
set grid
set multiplot layout 3,1 title "axial rub (paper's model): after onset at 0.06 s"
set key outside right font ",8"
set ylabel "z [nm]"
plot '../transient.csv' skip 1 using 1:($10*1e9) with lines lw 1 title "R.TD.z"
set ylabel "speed change [rad/s]"
plot '../transient.csv' skip 1 using 1:9 with lines lw 1 title "R.TD.twist_rate"
set xlabel "t [s]"
set ylabel "N, N m"
plot '../transient.csv' skip 1 using 1:12 with lines lw 1 title "B2.fz [N] (toward +z)", \
     '../transient.csv' skip 1 using 1:(-$13*100) with lines lw 1 title "-B2.torque x 100 [N m]"
unset multiplot
