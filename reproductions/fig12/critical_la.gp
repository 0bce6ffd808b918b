# The single capsule's critical La: (a) |z|/h against t (log scale) per La,
# (b) the fitted growth rate against La with its standard error, the zero
# and the paper's La_cr ≈ 18. Run in the tier's results directory (the sweep
# does): reads rates.dat (block 0: La rate err; block 1: La_cr err below
# above) and la<La>/lateral.dat. Writes critical_la_a/b.png and .svg.
if (!exists("res")) res = "default"
las = "18 20 21 22 23 24 26 30"
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"
files = ""; names = ""
do for [k = 1:words(las)] {
  f = "la".word(las, k)."/lateral.dat"
  if (ok(f)) { files = files." ".f; names = names." ".word(las, k) }
}
have_zero = ok("rates.dat") ? int(system("awk 'BEGIN{b=0} /^$/{e++} !/^#/ && NF>=4 && e>=2 {print 1; exit}' rates.dat")) : 0
if (have_zero) { lacr = real(system("awk '!/^#/ && NF>=4 {print $1}' rates.dat")); lacr_err = real(system("awk '!/^#/ && NF>=4 {print $2}' rates.dat")) }
set key outside right top
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 900,520 enhanced font ",11" } else { set terminal svg size 900,520 enhanced font "Helvetica,11" }
  set output "critical_la_a.".ext
  set title "Single capsule released at z_0 = 0.02h: |z|/h (tier ".res.")"
  set xlabel "t / t_{ad}"; set ylabel "|z| / h"; set logscale y; set yrange [0.005:0.1]
  if (words(files) == 0) { unset logscale y; set label 1 "no runs yet" at graph 0.5, 0.5 center; plot [0:1][0:1] 2 notitle; unset label 1 }
  else { plot for [i = 1:words(files)] word(files, i) using 1:(abs($2)) with lines lw 2 title "La = ".word(names, i), 0.05 with lines dt 3 lc rgb "gray" title "fit limit" }
  unset logscale y; set yrange [*:*]
  set output "critical_la_b.".ext
  set title "Lateral growth rate at the centreline (tier ".res.")"
  set xlabel "La"; set ylabel "growth rate of |z| (1 / t_{ad})"
  unset arrow
  set arrow 1 from 18, graph 0 to 18, graph 1 nohead dt 2 lc rgb "red"
  set label 2 "paper La_{cr} ≈ 18" at 18.2, graph 0.92 tc rgb "red"
  if (have_zero) { set arrow 2 from lacr, graph 0 to lacr, graph 1 nohead lc rgb "black"; set label 3 sprintf("La_{cr} = %.2f ± %.2f", lacr, lacr_err) at lacr + 0.2, graph 0.08 }
  if (ok("rates.dat")) { plot "rates.dat" index 0 using 1:2:3 with yerrorbars pt 7 lc rgb "#365c8d" title "fitted rate", 0 with lines lc rgb "gray" notitle }
  else { set label 1 "no runs yet" at graph 0.5, 0.5 center; plot [0:1][0:1] 2 notitle; unset label 1 }
  unset label 2; unset label 3
}
