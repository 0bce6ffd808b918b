# Speed against accuracy for the Fig. 2 scene (Re_p = 0.75, Doddi & Bagchi start):
# wall time of each run (2 threads) against the RMS distance of its lateral
# trajectory from the finest FP64 run, and against the digitised curve.
# Run in data/results/fig02/speed_accuracy (the Makefile does); reads speed_accuracy.dat.
set logscale xy
set grid
set xlabel "wall time [s], 2 threads"
set key top right
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 1000,480 enhanced font ",11" } else { set terminal svg size 1000,480 enhanced font "Helvetica,11" }
  set output "speed_accuracy.".ext
  set multiplot layout 1,2 title "Capsule pair in shear, Re_p = 0.75: speed against accuracy"
  set ylabel "RMS of z_c/a - finest FP64 run"
  plot "speed_accuracy.dat" index 0 using 2:($3 > 0 ? $3 : 1/0) with linespoints pt 7 lw 2 title "FP64", \
       "" index 0 using 2:($3 > 0 ? $3 : 1/0):(sprintf("a = %g", $1)) with labels offset 0,1 notitle, \
       "" index 1 using 2:3 with linespoints pt 5 lw 2 dt 2 title "FP32", \
       "" index 3 using 2:($3 > 0 ? $3 : 1/0) with linespoints pt 9 lw 2 dt 3 title "FP32, mesh at a - 0.45", \
       "" index 2 using 2:($3 > 0 ? $3 : 1/0) with points pt 11 ps 1.5 title "FP64, mesh at a - 0.45"
  set ylabel "RMS of y_c/(2a) - Doddi and Bagchi (2008)"
  plot "speed_accuracy.dat" index 0 using 2:4 with linespoints pt 7 lw 2 title "FP64", \
       "" index 0 using 2:4:(sprintf("a = %g", $1)) with labels offset 0,1 notitle, \
       "" index 1 using 2:4 with linespoints pt 5 lw 2 dt 2 title "FP32", \
       "" index 3 using 2:4 with linespoints pt 9 lw 2 dt 3 title "FP32, mesh at a - 0.45", \
       "" index 2 using 2:4 with points pt 11 ps 1.5 title "FP64, mesh at a - 0.45"
  unset multiplot
}
