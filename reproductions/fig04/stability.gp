# The Re_c = 100 stability map (issue 13, item 5): for each resolution a, the
# cells (Ma, collision): stable (filled circle) or stopped by a guard (cross),
# the stable ones coloured by their distance to the reference cell's position
# (errors.dat, written by `softpair analyse duct-migration --reference-run`).
# Columns: a, wall s, error/w, |dr|/w, Ma, tau, collision (0 BGK, 1 TRT), stable, t_end, name.
if (!exists("res")) res = "map"
set terminal pngcairo size 900,560 enhanced font ",11"
set output "stability_map.png"
set title "Re_c = 100, La = 10, 150 t_{ad}: colour = distance to a = 9, Ma = 0.1, TRT"
set xlabel "Mach number U_{max}/c_s   (tau = 1/2 + 3 Ma c_s w / Re_c, printed at each cell)"
set ylabel "a / {/Symbol D}x   (BGK below, TRT above)"
set xrange [0:0.3]
set yrange [5:10]
set ytics ("6" 6, "9" 9)
set cbrange [0:0.04]
set cblabel "distance to the reference cell / w"
set palette defined (0 "#1a9850", 0.5 "#fee08b", 1 "#d73027")
set key outside right top
set grid
# The paper's Table 2 (tau = 1): Ma = 0.64 at a = 9, 0.96 at a = 6, refused by softpair check.
set label 1 "Table 2, tau = 1:\na = 9: Ma 0.64\na = 6: Ma 0.96\nrefused (Ma > 0.3)" at 0.215,8.6 font ",9"
set arrow 1 from 0.27,9 to 0.3,9 lw 2 lc rgb "grey40"
set arrow 2 from 0.27,6 to 0.3,6 lw 2 lc rgb "grey40"
# Radius-corrected rows (names ending _r<delta>) are not map cells.
y(a, trt) = (strstrt(strcol(10), "_r") > 0) ? 1/0 : a + (trt - 0.5) * 0.6
plot "errors.dat" using 5:($8 > 0 ? y($1, $7) : 1/0):3 with points pt 7 ps 2.5 lc palette title "stable", \
     "errors.dat" using 5:($8 > 0 ? 1/0 : y($1, $7)) with points pt 2 ps 2.5 lw 2 lc rgb "black" title "stopped by a guard", \
     "errors.dat" using 5:(y($1, $7) + 0.35):(sprintf("%s %.3f", $7 > 0 ? "TRT" : "BGK", $6)) with labels font ",8" notitle
