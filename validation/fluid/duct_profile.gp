# Plot of the demo's duct-flow profiles (softpair demo): simulation vs series solution.
# usage: gnuplot -e "datafile='out/demo/duct_profile.csv'; outfile='out/demo/duct_profile.png'" duct_profile.gp
set datafile separator ","
set terminal pngcairo size 900,420 enhanced font ",11"
set output outfile
set multiplot layout 1,2 title "Steady flow in a rectangular duct (w/h = 2): SoftPair vs series solution"
set xlabel "z / h (short side)"
set ylabel "u / U_{max}"
set key bottom center
plot datafile using (strcol(1) eq "z" ? $2 : 1/0):3 with points pt 7 ps 0.8 title "LB", \
     "" using (strcol(1) eq "z" ? $2 : 1/0):4 with lines lw 2 title "series"
set xlabel "y / h (long side)"
plot datafile using (strcol(1) eq "y" ? $2 : 1/0):3 with points pt 7 ps 0.8 title "LB", \
     "" using (strcol(1) eq "y" ? $2 : 1/0):4 with lines lw 2 title "series"
unset multiplot
