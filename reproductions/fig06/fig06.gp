# Fig. 6 of Owen & Krueger (2022): snapshots of one pair per trajectory type,
# the capsules' outlines in the mid-plane (leading red, lagging blue), six
# times from the start to the run's end, top to bottom; x from the pair's
# centre of mass (so the axial distances between snapshots are not to scale,
# as in the paper), z from the duct axis, walls at z = +-2.5a. Run in the
# tier's results directory (the sweep does): reads <run>/outlines.dat
# (written by `softpair analyse pair-outlines`; its header names the type).
# Writes fig06.png and fig06.svg.
if (!exists("res")) res = "default"
# The paper's order of the types: (a) swap & scatter, (b) pass & scatter,
# (c) scatter, (d) capture, (e) swap & capture, (f) pass & capture.
runs = "la100_dx3_lead0.2_lag0.1 la100_dx3_lead0.5_lag0.2 la100_dx3_lead0.2_lag-0.5 la10_dx3_lead0.2_lag-0.1 la100_dx3_lead0.2_lag-0.1 la100_dx3_lead0.3_lag0.1"
# The start of each column: La, z0_lead and z0_lag (all dx0 = 3a).
start(r) = system("echo '".r."' | sed 's/^la\\([0-9]*\\)_dx3_lead\\([-0-9.]*\\)_lag\\(.*\\)$/La = \\1, z0 = \\2h \\/ \\3h/'")
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"
type(f) = system("head -1 '".f."' | sed 's/.*; type //; s/ & / and /g'")
stamp(f, j) = system("grep '^# t = ' '".f."' | sed -n '".(j + 1)."p' | sed 's/# t = //; s/ t_ad//'")
# A run that decided early (a scatter ends 40-60 t_ad in) has fewer surfaces
# than six; its column ends with the last one.
snapshots(f) = int(system("grep -c '^# t = ' '".f."'"))
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 1500,1100 enhanced font ",9" } else { set terminal svg size 1500,1100 enhanced font "Helvetica,9" }
  set output "fig06.".ext
  set multiplot layout 6,6 columnsfirst title "Fig. 6: one pair per trajectory type, outlines in the mid-plane, leading red, lagging blue (z0 = leading / lagging; tier ".res.")"
  set size ratio -1
  set xrange [-7:7]
  set yrange [-2.5:2.5]
  set xtics 2 format ""
  set ytics 2.5 format ""
  do for [k = 1:6] {
    f = word(runs, k)."/outlines.dat"
    do for [j = 0:5] {
      if (j == 0) { set title "(".substr("abcdef", k, k).") ".start(word(runs, k))."\n".(ok(f) ? type(f) : "(not run)") enhanced } else { unset title }
      if (ok(f) && j < snapshots(f)) {
        set label 1 "t = ".sprintf("%.0f", real(stamp(f, j)))." t_{ad}" at graph 0.02, 0.85 front
        plot f index 2 * j with lines lw 1.5 lc rgb "#d62728" notitle, f index 2 * j + 1 with lines lw 1.5 lc rgb "#1f77b4" notitle
      } else {
        unset border; unset tics
        plot NaN notitle
        set border; set xtics 2 format ""; set ytics 2.5 format ""
      }
      unset label 1
    }
  }
  unset multiplot
}
