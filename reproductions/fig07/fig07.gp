# Fig. 7 of Owen & Krueger (2022): the trajectory type of a homogeneous
# capsule pair over the starts, one panel per (La, dx0): La = 1, 10, 100 top
# to bottom, dx0 = 3a, 5a, 7a left to right; lagging z0 across, leading z0 up.
# Run in the tier's results directory (the sweep does): reads map.dat
# (written by `softpair analyse duct-pair`; a block per panel run, in
# ascending (La, dx0), its header "# block N: La = .., dx0 = ..a; ...":
# z0_lag/h, z0_lead/h, type, stability, name). A panel is found by its
# header, so a map still being run draws its panels in place. Writes
# fig07.png, .svg.
# Background as the paper: dark grey a stable pair, light grey partially
# stable, white scattered (or undecided: a cross).
if (!exists("res")) res = "default"
las = "1 10 100"
dxs = "3 5 7"
types = "swap-and-scatter pass-and-scatter capture scatter swap-and-capture pass-and-capture"
pts = "8 10 7 6 9 11"
cols = "#d62728 #ff7f0e #1f77b4 #7f7f7f #2ca02c #9467bd"
bg(s) = s == 1 ? 0x606060 : s == 2 ? 0xc8c8c8 : 0xffffff
# the block of panel (La, dx0), or -1 when the map has none yet
block(la, dx) = int(system(sprintf("sed -n 's/^# block \\([0-9]*\\): La = %s, dx0 = %sa;.*/\\1/p' map.dat | grep . || echo -1", la, dx)))

do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 1200,1150 enhanced font ",10" } else { set terminal svg size 1200,1150 enhanced font "Helvetica,10" }
  set output "fig07.".ext
  set multiplot layout 3,3 title "Fig. 7: pair trajectory types (tier ".res.")" margins 0.06,0.98,0.13,0.94 spacing 0.07,0.08
  set key horizontal maxrows 1 width -2 samplen 1 at screen 0.5, 0.045 center center
  set xrange [-0.56:0.56]
  set yrange [-0.06:0.56]
  set xtics 0.1 format "%.1f"
  set ytics 0.1 format "%.1f"
  set xlabel "z_0^{lag} / h"
  set ylabel "z_0^{lead} / h"
  keyed = 0
  do for [i = 1:3] {
    do for [j = 1:3] {
      b = block(word(las, i), word(dxs, j))
      set title "La = ".word(las, i).", {/Symbol d}x_0 = ".word(dxs, j)."a"
      if (b >= 0) {
        plot "map.dat" index b using 1:2:(0.05):(0.05):(bg($4)) with boxxyerror fs solid 1.0 noborder lc rgb variable notitle, \
             for [t = 1:6] "map.dat" index b using 1:($3 == t ? $2 : 1/0) with points pt int(word(pts, t)) ps 1.3 lc rgb word(cols, t) \
               title (keyed ? "" : word(types, t)), \
             "map.dat" index b using 1:($3 == 0 ? $2 : 1/0) with points pt 2 ps 1.5 lc rgb "black" title (keyed ? "" : "undecided")
        keyed = 1
      } else {
        set label 1 "not run" at 0, 0.25 center
        plot NaN notitle
        unset label 1
      }
    }
  }
  unset multiplot
}
