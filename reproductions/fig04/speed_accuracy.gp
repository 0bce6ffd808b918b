# Speed against accuracy for the Fig. 4 scene (issue 13, item 6): Re_c = 10,
# La = 100, released on the diagonal; wall time of each run (one core, two
# runs side by side) against the distance of its fitted radial equilibrium
# from the finest FP64 run's, with the fit's standard error as the bar.
# Run in data/results/fig04/speed_accuracy (the sweep's post step does);
# reads errors.dat (columns in its header).
set logscale xy
set grid
set xlabel "wall time of a 600 t_{ad} run [s], one core"
set ylabel "|r_{eq} - r_{eq}(a = 9, FP64)| / w"
set key top right
set format y "10^{%T}"
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 800,560 enhanced font ",11" } else { set terminal svg size 800,560 enhanced font "Helvetica,11" }
  set output "speed_accuracy.".ext
  set title "Capsule in a square duct, Re_c = 10, La = 100, on the diagonal: speed against accuracy"
  plot "errors.dat" index 0 using 2:($3 > 0 ? $3 : 1/0):($3 > 0 ? $10 : 1/0) with yerrorlines pt 7 lw 2 title "FP64", \
       "" index 0 using 2:($3 > 0 ? $3 : 1/0):(sprintf("a = %g", $1)) with labels offset 0,1.2 notitle, \
       "" index 1 using 2:($3 > 0 ? $3 : 1/0):($3 > 0 ? $10 : 1/0) with yerrorlines pt 5 lw 2 dt 2 title "FP32", \
       "" index 1 using 2:($3 > 0 ? $3 : 1/0):(sprintf("a = %g", $1)) with labels offset 0,-1.2 notitle
}
