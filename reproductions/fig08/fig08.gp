# Fig. 8 of Owen & Krueger (2022): the axial distance dx(t) of pairs with
# dx0 = 3a, z0_lead = 0.2h and z0_lag from -0.5h to 0.5h, (a) La = 10,
# (b) La = 100; line style by trajectory type. Drawn from Fig. 7's runs: run
# in Fig. 7's tier directory (the Fig. 7 sweep does, after fig07.gp); reads
# <run>/pair.dat (t/t_ad, dx/a, z_lead/h, z_lag/h; its header names the type).
# Writes fig08a, fig08b as PNG and SVG.
reset  # this script runs after fig07.gp in one gnuplot
if (!exists("res")) res = "default"
lags = "-0.5 -0.4 -0.3 -0.2 -0.1 0 0.1 0.2 0.3 0.4 0.5"
run(la, k) = "la".la."_dx3_lead0.2_lag".word(lags, k)."/pair.dat"
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"
type(f) = system("head -1 '".f."' | sed 's/.*; type //; s/ & / and /g'")
# line style by type: solid capture, dashed swap & capture, dotted pass & capture,
# dash-dot the scattering types
dash(t) = (t eq "capture, stable" || t eq "capture, partially stable") ? 1 : \
          strstrt(t, "swap and capture") ? 2 : strstrt(t, "pass and capture") ? 3 : 4
cols = "#440154 #482878 #3e4a89 #31688e #26828e #1f9e89 #35b779 #6ece58 #b5de2b #fde725 #e5a000"
set xlabel "t / t_{ad}"
set ylabel "{/Symbol d}x / a"
set key below
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 800,640 enhanced font ",11" } else { set terminal svg size 800,640 enhanced font "Helvetica,11" }
  do for [p = 1:2] {
    la = word("10 100", p)
    set output "fig08".word("a b", p).".".ext
    set title "Fig. 8(".word("a b", p)."): La = ".la.", {/Symbol d}x_0 = 3a, z_0^{lead} = 0.2h (tier ".res.")"
    set yrange [-11:11]
    set xrange [0:*]
    # the runs present, with their dash style and label (gnuplot cannot skip
    # a missing file inside one plot command)
    files = ""; dashes = ""; ks = ""
    do for [k = 1:11] {
      if (ok(run(la, k))) { files = files." ".run(la, k); dashes = dashes." ".dash(type(run(la, k))); ks = ks." ".k }
    }
    if (words(files) > 0) {
      plot for [i = 1:words(files)] word(files, i) using 1:2 with lines lw 2 dt int(word(dashes, i)) \
           lc rgb word(cols, int(word(ks, i))) \
           title "z_0^{lag} = ".word(lags, int(word(ks, i)))."h: ".type(word(files, i))
    } else {
      set label 1 "no runs yet" at graph 0.5, 0.5 center
      plot [0:1][0:1] 2 notitle
      unset label 1
    }
  }
}
