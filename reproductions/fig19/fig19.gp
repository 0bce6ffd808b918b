# Fig. 19 of Owen & Krueger (2022): the focusing times (0.05a = 0.02h) of captured pairs against
# (a) La (set A, Fig. 9's runs), (b) z0 at La = 90 (set D, Fig. 16's), (c) dx0
# at La = 36 (set C, Fig. 14's), from each set's dynamics.dat (written by
# `softpair analyse pair-dynamics`; columns in its header). Run in
# data/results/fig19/<tier>/ (make fig19 does). Writes fig19a/b/c.png and .svg.
if (!exists("res")) res = "default"
set_dir(s) = "../../".word("fig09 fig16 fig14", s)."/".res."/dynamics.dat"
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"
# rows of f with a number in column c (gnuplot stops on a plot without one)
nvalid(f, c) = int(system("awk '!/^#/ && NF >= ".c." && $".c." !~ /NaN/ {n++} END {print n + 0}' '".f."'"))
xcol(s) = s == 1 ? 2 : s == 2 ? 4 : 3
# (not word() of one string: "{/Symbol d}x_0/a" holds a space)
xlab(s) = s == 1 ? "La" : s == 2 ? "z_0^{lead}/h" : "{/Symbol d}x_0/a"
set key top left Left reverse
# a small margin on x so that the end points and their error bars are not cut off
set offsets graph 0.03, graph 0.03, 0, 0
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 700,500 enhanced font ",11" } else { set terminal svg size 700,500 enhanced font "Helvetica,11" }
  do for [s = 1:3] {
    set output "fig19".word("a b c", s).".".ext
    set title "Fig. 19(".word("a b c", s)."): focusing times (0.05a = 0.02h) (tier ".res.")"
    set xlabel xlab(s)
    set ylabel "t_{focus} / t_{ad}"
    f = set_dir(s)
    if (ok(f) && nvalid(f, 18) > 0) {
      plot f using (column(xcol(s))):18 with linespoints pt 7 title "lateral (leading capsule)", \
           f using (column(xcol(s))):21 with linespoints pt 5 dt 2 title "axial"
    } else {
      set label 1 (ok(f) ? "no value yet in this set" : "set not run yet") at graph 0.5, 0.5 center
      plot [0:1][0:1] 2 notitle
      unset label 1
    }
  }
}
