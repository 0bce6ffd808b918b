# Fig. 9 of Owen & Krueger (2022): lateral position z(t)/h of the leading
# (solid) and lagging (dashed) capsule of pairs released at +-0.2h, dx0 = 3a,
# and of the single capsule (dotted) released at 0.2h, one colour per La.
# Run in the tier's results directory (the sweep does): reads pair_la<La>/pair.dat
# and single_la<La>/lateral.dat (written by `softpair analyse pair-dynamics`).
# Writes fig09.png and fig09.svg.
if (!exists("res")) res = "default"
las = "5 10 15 17 18 20 36 50 60 90 125"
cols = "#440154 #482878 #3e4a89 #31688e #26828e #1f9e89 #35b779 #6ece58 #b5de2b #fde725 #e5a000"
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"
set xlabel "t / t_{ad}"
set ylabel "z / h"
set key outside right top
set yrange [-0.5:0.5]
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 1000,600 enhanced font ",11" } else { set terminal svg size 1000,600 enhanced font "Helvetica,11" }
  set output "fig09.".ext
  set title "Fig. 9: lateral positions, pairs at {/Symbol \261}0.2h, {/Symbol d}x_0 = 3a; single capsule dotted (tier ".res.")"
  files = ""; ks = ""
  do for [k = 1:words(las)] {
    f = "pair_la".word(las, k)."/pair.dat"
    if (ok(f)) { files = files." ".f; ks = ks." ".k }
  }
  singles = ""; sk = ""
  do for [k = 1:words(las)] {
    f = "single_la".word(las, k)."/lateral.dat"
    if (ok(f)) { singles = singles." ".f; sk = sk." ".k }
  }
  if (words(files) + words(singles) > 0) {
    plot for [i = 1:words(files)] word(files, i) using 1:3 with lines lw 2 lc rgb word(cols, int(word(ks, i))) \
           title "La = ".word(las, int(word(ks, i))), \
         for [i = 1:words(files)] word(files, i) using 1:4 with lines lw 2 dt 2 lc rgb word(cols, int(word(ks, i))) notitle, \
         for [i = 1:words(singles)] word(singles, i) using 1:2 with lines lw 1.5 dt 3 lc rgb word(cols, int(word(sk, i))) notitle
  } else { set label 1 "no runs yet" at graph 0.5, 0.5 center; plot [0:1][0:1] 2 notitle; unset label 1 }
}
