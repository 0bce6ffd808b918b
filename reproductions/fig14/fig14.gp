# Fig. 14 of Owen & Krueger (2022): La = 36, both capsules released at z_eq,
# dx0 = 3a ... 11a: (a) z(t)/h of both capsules, (b) dx(t)/a with the first
# minima t_ax (dynamics.dat column 10) marked. Run in the tier's results
# directory (the sweep does). Writes fig14a/b.png and .svg.
if (!exists("res")) res = "default"
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"
cols = "#440154 #472d7b #3b528b #2c728e #21918c #28ae80 #5ec962 #addc30 #fde725"
files = ""; ks = ""
do for [d = 3:11] {
  f = "pair_dx".d."/pair.dat"
  if (ok(f)) { files = files." ".f; ks = ks." ".d }
}
set key outside right top
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 900,520 enhanced font ",11" } else { set terminal svg size 900,520 enhanced font "Helvetica,11" }
  set output "fig14a.".ext
  set title "Fig. 14(a): lateral positions, La = 36 (tier ".res.")"
  set xlabel "t / t_{ad}"; set ylabel "z / h"; set logscale x
  if (words(files) > 0) {
    plot for [i = 1:words(files)] word(files, i) using ($1 > 0 ? $1 : 1/0):3 with lines lw 2 lc rgb word(cols, int(word(ks, i)) - 2) title "{/Symbol d}x_0 = ".word(ks, i)."a", \
         for [i = 1:words(files)] word(files, i) using ($1 > 0 ? $1 : 1/0):4 with lines lw 2 dt 2 lc rgb word(cols, int(word(ks, i)) - 2) notitle
  } else { set label 1 "no runs yet" at graph 0.5, 0.5 center; plot [1:10][0:1] 2 notitle; unset label 1 }
  set output "fig14b.".ext
  set title "Fig. 14(b): axial distance; vertical lines at t_{ax} (tier ".res.")"
  set ylabel "{/Symbol d}x / a"
  unset arrow
  if (ok("dynamics.dat")) {
    stats "dynamics.dat" using 10 nooutput
  }
  if (words(files) > 0) {
    plot for [i = 1:words(files)] word(files, i) using ($1 > 0 ? $1 : 1/0):2 with lines lw 2 lc rgb word(cols, int(word(ks, i)) - 2) title "{/Symbol d}x_0 = ".word(ks, i)."a", \
         (ok("dynamics.dat") ? "dynamics.dat" : "/dev/null") using 10:(0):(0):(12) with vectors nohead dt 3 lc rgb "grey50" title "t_{ax}"
  } else { set label 1 "no runs yet" at graph 0.5, 0.5 center; plot [1:10][0:1] 2 notitle; unset label 1 }
  unset logscale x
}
