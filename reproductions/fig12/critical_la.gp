# The critical La from growth rates near the centreline: (a) |z|/h of the
# single capsules and half the lateral distance of the pairs against t (log
# scale); (b) the fitted growth rates against La with their standard errors,
# the zeros and the paper's La_cr (18 single, 15 pairs). Run in the tier's
# results directory (the sweep does): reads rates.dat and <run>/lateral.dat.
# Writes critical_la_a/b.png and .svg.
if (!exists("res")) res = "default"
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"
singles = system("ls -d la*/lateral.dat 2>/dev/null | sort -t a -k2 -n | tr '\\n' ' '")
pairs = system("ls -d pair_la*/lateral.dat 2>/dev/null | sort | tr '\\n' ' '")
block(name) = "< awk '/^# critical La, ".name."/{b=1;next} /^#/{b=0} b && NF==3' rates.dat"
zero(name, col) = system("awk '/^# the zero of the rate, ".name."/{b=1;next} /^#/{b=0} b && NF==4 {print $".col."}' rates.dat")
zs = ok("rates.dat") ? zero("single", 1) : ""; zse = ok("rates.dat") ? zero("single", 2) : ""
zp = ok("rates.dat") ? zero("pairs", 1) : ""; zpe = ok("rates.dat") ? zero("pairs", 2) : ""
label(f) = system("dirname ".f)
set key outside right top
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 960,540 enhanced font ",11" } else { set terminal svg size 960,540 enhanced font "Helvetica,11" }
  set output "critical_la_a.".ext
  set title "Released near the centreline (z_0 = ±0.02h): |z|/h, single (solid) and pair half-distance (dashed) (tier ".res.")"
  set xlabel "t / t_{ad}"; set ylabel "|z| / h"; set logscale y; set xrange [*:*]; set yrange [0.001:0.1]
  if (words(singles) + words(pairs) == 0) { unset logscale y; set label 1 "no runs yet" at graph 0.5, 0.5 center; plot [0:1][0:1] 2 notitle; unset label 1 }
  else { plot for [i = 1:words(singles)] word(singles, i) using 1:(abs($2)) with lines lw 2 title label(word(singles, i)) noenhanced, \
              for [i = 1:words(pairs)] word(pairs, i) using 1:(abs($2)) with lines lw 2 dt 2 title label(word(pairs, i)) noenhanced, \
              0.05 with lines dt 3 lc rgb "gray" title "fit limit" }
  unset logscale y; set yrange [*:*]
  set output "critical_la_b.".ext
  set title "Lateral growth rate at the centreline (tier ".res.")"
  set xlabel "La"; set ylabel "growth rate (1 / t_{ad})"; set xrange [14:31]
  unset arrow; unset label
  set arrow 1 from 18, graph 0 to 18, graph 1 nohead dt 2 lc rgb "#365c8d"
  set arrow 2 from 15, graph 0 to 15, graph 1 nohead dt 2 lc rgb "#e5a000"
  set label 2 "paper: single 18, pairs 15" at graph 0.02, graph 0.95
  if (zs ne "") { set arrow 3 from real(zs), graph 0 to real(zs), graph 1 nohead lw 2 lc rgb "#365c8d"; set label 3 sprintf("single %.2f ± %.2f", real(zs), real(zse)) at graph 0.02, graph 0.88 tc rgb "#365c8d" }
  if (zp ne "") { set arrow 4 from real(zp), graph 0 to real(zp), graph 1 nohead lw 2 lc rgb "#e5a000"; set label 4 sprintf("pairs %.2f ± %.2f", real(zp), real(zpe)) at graph 0.02, graph 0.81 tc rgb "#e5a000" }
  if (ok("rates.dat")) { plot block("single") using 1:2:3 with yerrorbars pt 7 lc rgb "#365c8d" title "single capsule", \
                              block("pairs") using 1:2:3 with yerrorbars pt 5 lc rgb "#e5a000" title "pair", 0 with lines lc rgb "gray" notitle }
  else { set label 1 "no runs yet" at graph 0.5, 0.5 center; plot [0:1][0:1] 2 notitle; unset label 1 }
  unset arrow; unset label
}
