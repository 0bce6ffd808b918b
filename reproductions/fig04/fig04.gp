# Fig. 4 of Owen & Krueger (2022): cross-sectional trajectories and lateral
# equilibria of one capsule in a square duct, (a) Re_c = 10, (b) Re_c = 100,
# La = 1, 5, 10, 50, 100. Run in the tier's results directory (the sweep does):
# reads <run>/trajectory.dat (t/t_ad, y/w, z/w, r/w; written by
# `softpair analyse duct-migration`); writes fig04a, fig04b as PNG and SVG.
# Grey circle: the start; filled symbol: the last position. Dashed grey: the
# symmetry lines (diagonals and face axes); the box: the walls at |y|, |z| = w.
if (!exists("res")) res = "default"
la = "1 5 10 50 100"
colour(i) = word("#1f77b4 #ff7f0e #2ca02c #d62728 #9467bd", i)
run(re, i) = "re".re."_la".word(la, i)."/trajectory.dat"
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"

set size square
set xrange [0:1]
set yrange [0:1]
set xlabel "y / w"
set ylabel "z / w"
set key outside right top
set arrow 1 from 0,0 to 1,1 nohead dt 2 lc rgb "grey60"
set arrow 2 from 0,0 to 1,0 nohead dt 2 lc rgb "grey60"
set arrow 3 from 0,0 to 0,1 nohead dt 2 lc rgb "grey60"

do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 760,620 enhanced font ",11" } else { set terminal svg size 760,620 enhanced font "Helvetica,11" }
  do for [p = 1:2] {
    re = word("10 100", p)
    set output "fig04".word("a b", p).".".ext
    set title "Fig. 4(".word("a b", p)."): Re_c = ".re." (tier ".res.")"
    files = ""
    do for [i = 1:5] { if (ok(run(re, i))) { files = files." ".i } }
    extra = (p == 1 && ok("re10_la10_start2/trajectory.dat")) ? 1 : 0
    if (strlen(files) == 0) { set label 9 "no runs at this tier" at 0.3,0.5; plot NaN notitle; unset label 9 }
    if (strlen(files) > 0 && !extra) {
    plot for [k in files] run(re, int(k)) using 2:3 with lines lw 2 lc rgb colour(int(k)) title "La = ".word(la, int(k)), \
         for [k in files] run(re, int(k)) every ::0::0 using 2:3 with points pt 6 ps 1.6 lc rgb "grey50" notitle, \
         for [k in files] "< tail -n 1 ".run(re, int(k)) using 2:3 with points pt 7 ps 1.6 lc rgb colour(int(k)) notitle
    }
    if (strlen(files) > 0 && extra) {
    plot for [k in files] run(re, int(k)) using 2:3 with lines lw 2 lc rgb colour(int(k)) title "La = ".word(la, int(k)), \
         for [k in files] run(re, int(k)) every ::0::0 using 2:3 with points pt 6 ps 1.6 lc rgb "grey50" notitle, \
         for [k in files] "< tail -n 1 ".run(re, int(k)) using 2:3 with points pt 7 ps 1.6 lc rgb colour(int(k)) notitle, \
         "re10_la10_start2/trajectory.dat" using 2:3 with lines lw 1.5 dt 3 lc rgb colour(3) title "La = 10, second start", \
         "" every ::0::0 using 2:3 with points pt 6 ps 1.6 lc rgb "grey50" notitle, \
         "< tail -n 1 re10_la10_start2/trajectory.dat" using 2:3 with points pt 5 ps 1.4 lc rgb colour(3) notitle
    }
  }
}
