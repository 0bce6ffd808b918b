# Fig. 10 of Owen & Krueger (2022): the axial distance dx(t)/a of the set-A
# pairs (Fig. 9's runs), one colour per La. Run after fig09.gp in Fig. 9's
# tier directory (the Fig. 9 sweep does). Writes fig10.png and fig10.svg.
reset
if (!exists("res")) res = "default"
las = "5 10 15 17 18 20 36 50 60 90 125"
cols = "#440154 #482878 #3e4a89 #31688e #26828e #1f9e89 #35b779 #6ece58 #b5de2b #fde725 #e5a000"
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"
set xlabel "t / t_{ad}"
set ylabel "{/Symbol d}x / a"
set key outside right top
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 1000,600 enhanced font ",11" } else { set terminal svg size 1000,600 enhanced font "Helvetica,11" }
  set output "fig10.".ext
  set title "Fig. 10: axial distance, pairs of Fig. 9 (tier ".res.")"
  files = ""; ks = ""
  do for [k = 1:words(las)] {
    f = "pair_la".word(las, k)."/pair.dat"
    if (ok(f)) { files = files." ".f; ks = ks." ".k }
  }
  if (words(files) > 0) {
    plot for [i = 1:words(files)] word(files, i) using 1:2 with lines lw 2 lc rgb word(cols, int(word(ks, i))) \
         title "La = ".word(las, int(word(ks, i)))
  } else { set label 1 "no runs yet" at graph 0.5, 0.5 center; plot [0:1][0:1] 2 notitle; unset label 1 }
}
