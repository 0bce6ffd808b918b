# Fig. 11 of Owen & Krueger (2022): chi = 0.2, La = 15: (a) z(t)/h of the pairs
# released at +-0.2h with dx0 = 3a and 6a, and of the single capsule (dotted);
# (b) their dx(t)/a. Run in the tier's results directory (the sweep does).
# Writes fig11a/b.png and .svg.
if (!exists("res")) res = "default"
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"
set key outside right top
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 900,520 enhanced font ",11" } else { set terminal svg size 900,520 enhanced font "Helvetica,11" }
  set output "fig11a.".ext
  set title "Fig. 11(a): lateral positions, {/Symbol c} = 0.2, La = 15 (tier ".res.")"
  set xlabel "t / t_{ad}"; set ylabel "z / h"; set yrange [-0.5:0.5]
  plot (ok("pair_dx3/pair.dat") ? "pair_dx3/pair.dat" : "/dev/null") using 1:3 with lines lw 2 lc rgb "#1f77b4" title "{/Symbol d}x_0 = 3a, leading", \
       (ok("pair_dx3/pair.dat") ? "pair_dx3/pair.dat" : "/dev/null") using 1:4 with lines lw 2 dt 2 lc rgb "#1f77b4" title "lagging", \
       (ok("pair_dx6/pair.dat") ? "pair_dx6/pair.dat" : "/dev/null") using 1:3 with lines lw 2 lc rgb "#d62728" title "{/Symbol d}x_0 = 6a, leading", \
       (ok("pair_dx6/pair.dat") ? "pair_dx6/pair.dat" : "/dev/null") using 1:4 with lines lw 2 dt 2 lc rgb "#d62728" title "lagging", \
       (ok("single/lateral.dat") ? "single/lateral.dat" : "/dev/null") using 1:2 with lines lw 1.5 dt 3 lc rgb "black" title "single"
  set output "fig11b.".ext
  set title "Fig. 11(b): axial distance (tier ".res.")"
  set ylabel "{/Symbol d}x / a"; set autoscale y
  # no pair finished yet (the single capsule alone): an empty panel, not an error
  if (!ok("pair_dx3/pair.dat") && !ok("pair_dx6/pair.dat")) { set xrange [0:4000]; set yrange [0:10] }
  plot (ok("pair_dx3/pair.dat") ? "pair_dx3/pair.dat" : "/dev/null") using 1:2 with lines lw 2 lc rgb "#1f77b4" title "{/Symbol d}x_0 = 3a", \
       (ok("pair_dx6/pair.dat") ? "pair_dx6/pair.dat" : "/dev/null") using 1:2 with lines lw 2 lc rgb "#d62728" title "{/Symbol d}x_0 = 6a"
}
