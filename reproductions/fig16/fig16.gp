# Fig. 16 of Owen & Krueger (2022): La = 90, dx0 = 3a, z0_lag = -z0_lead in
# [0.1h, 0.45h]: (a) z(t)/h of both capsules; (b) dx(t)/a; (c) the pair's
# lateral centre of mass against dx; (d) the half lateral distance against
# time beside the single capsule (dotted). Run in the tier's results directory
# (the sweep does): reads pair_z<z0>/pair.dat, single_z<z0>/lateral.dat.
# Writes fig16a-d.png and .svg.
if (!exists("res")) res = "default"
zs = "0.1 0.15 0.2 0.25 0.3 0.35 0.4 0.45"
cols = "#440154 #46327e #365c8d #277f8e #1fa187 #4ac16d #a0da39 #e5a000"
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"
files = ""; ks = ""; singles = ""; sk = ""
do for [k = 1:words(zs)] {
  f = "pair_z".word(zs, k)."/pair.dat"
  if (ok(f)) { files = files." ".f; ks = ks." ".k }
  g = "single_z".word(zs, k)."/lateral.dat"
  if (ok(g)) { singles = singles." ".g; sk = sk." ".k }
}
col(i) = word(cols, int(word(ks, i)))
set key outside right top
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 900,560 enhanced font ",11" } else { set terminal svg size 900,560 enhanced font "Helvetica,11" }
  if (words(files) == 0) {
    set output "fig16a.".ext; set label 1 "no runs yet" at graph 0.5, 0.5 center; plot [0:1][0:1] 2 notitle; unset label 1
  } else {
    set output "fig16a.".ext
    set title "Fig. 16(a): lateral positions, La = 90 (tier ".res.")"
    set xlabel "t / t_{ad}"; set ylabel "z / h"; set yrange [-0.5:0.5]
    plot for [i = 1:words(files)] word(files, i) using 1:3 with lines lw 2 lc rgb col(i) title "z_0 = ".word(zs, int(word(ks, i)))."h", \
         for [i = 1:words(files)] word(files, i) using 1:4 with lines lw 2 dt 2 lc rgb col(i) notitle
    set output "fig16b.".ext
    set title "Fig. 16(b): axial distance (tier ".res.")"
    set ylabel "{/Symbol d}x / a"; set autoscale y
    plot for [i = 1:words(files)] word(files, i) using 1:2 with lines lw 2 lc rgb col(i) title "z_0 = ".word(zs, int(word(ks, i)))."h"
    set output "fig16c.".ext
    set title "Fig. 16(c): lateral centre of mass against axial distance (tier ".res.")"
    set xlabel "{/Symbol d}x / a"; set ylabel "(z_{lead} + z_{lag}) / 2h"
    plot for [i = 1:words(files)] word(files, i) using 2:(($3 + $4) / 2) with lines lw 1.5 lc rgb col(i) title "z_0 = ".word(zs, int(word(ks, i)))."h"
    set output "fig16d.".ext
    set title "Fig. 16(d): half lateral distance, single capsule dotted (tier ".res.")"
    set xlabel "t / t_{ad}"; set ylabel "(z_{lead} - z_{lag}) / 2h"
    plot for [i = 1:words(files)] word(files, i) using 1:(($3 - $4) / 2) with lines lw 2 lc rgb col(i) title "z_0 = ".word(zs, int(word(ks, i)))."h", \
         for [i = 1:words(singles)] word(singles, i) using 1:2 with lines lw 1.5 dt 3 lc rgb word(cols, int(word(sk, i))) notitle
  }
}
