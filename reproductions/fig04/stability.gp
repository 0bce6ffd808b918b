# The Re_c = 100 stability map (issue 13, item 5): for each resolution a, the
# cells (Ma, collision): stable (filled) or stopped by a guard (cross), the
# stable ones coloured by their distance to the finest stable cell's position
# (errors.dat, written by `softpair analyse duct-migration --reference-run`).
# Columns: a, wall s, error/w, |dr|/w, Ma, tau, collision (0 BGK, 1 TRT), stable, t_end, name.
if (!exists("res")) res = "map"
set terminal pngcairo size 900,560 enhanced font ",11"
set output "stability_map.png"
set title "Re_c = 100, La = 10: stability and the position after 150 t_{ad} against a = 9, Ma = 0.1, TRT"
set xlabel "Mach number U_{max}/c_s  (tau = 1/2 + 3 Ma c_s w / Re_c)"
set ylabel "a / {/Symbol D}x,  BGK (left) and TRT (right of each a)"
set xrange [0:0.3]
set yrange [5:10]
set ytics ("6" 6, "9" 9)
set logscale cb
set cblabel "distance to the reference cell / w"
set key outside right top
set grid
# Offset: BGK below, TRT above each a, so the two collisions sit side by side.
plot "errors.dat" using 5:($1 + ($7 - 0.5) * 0.6):(($8 > 0) ? ($3 > 0 ? $3 : 1e-6) : 1/0) with points pt 7 ps 2.5 lc palette title "stable (colour: error)", \
     "errors.dat" using 5:($1 + ($7 - 0.5) * 0.6):(($8 > 0) ? 1/0 : 1) with points pt 2 ps 2.5 lw 2 lc rgb "black" title "stopped by a guard", \
     "errors.dat" using 5:($1 + ($7 - 0.5) * 0.6 + 0.35):(sprintf("%s %.3f", $7 > 0 ? "TRT" : "BGK", $6)) with labels font ",8" notitle
