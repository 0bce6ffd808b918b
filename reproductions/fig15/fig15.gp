# Fig. 15 of Owen & Krueger (2022), set C: (a) t_ax against dx0 with the
# paper's exp(0.85 dx0/a) through the smallest dx0 (dashed); our fitted law
# is in summary.json (paper_statements); (b) z_lag and (c) dx against
# t - t_ax. Run after fig14.gp in Fig. 14's tier directory. Writes
# fig15a/b/c.png and .svg.
reset
if (!exists("res")) res = "default"
ok(f) = system("test -r '".f."' && echo 1 || echo 0") eq "1"
tax(d) = real(system("awk '!/^#/ && $3 == ".d." {print $10}' dynamics.dat 2>/dev/null | head -1"))
cols = "#440154 #472d7b #3b528b #2c728e #21918c #28ae80 #5ec962 #addc30 #fde725"
# t_ax per dx0, read once: calling tax() inside a plot's using expression ran
# awk once per data row (minutes for nine runs).
array TAX[11]
do for [d = 3:11] { TAX[d] = tax(d) }
set key top left
do for [term in "pngcairo svg"] {
  ext = term eq "pngcairo" ? "png" : "svg"
  if (ext eq "png") { set terminal pngcairo size 700,500 enhanced font ",11" } else { set terminal svg size 700,500 enhanced font "Helvetica,11" }
  set output "fig15a.".ext
  set title "Fig. 15(a): axial attraction time (tier ".res.")"
  set xlabel "{/Symbol d}x_0 / a"; set ylabel "t_{ax} / t_{ad}"; set logscale y
  if (ok("dynamics.dat") && int(system("awk '!/^#/ && $10 !~ /NaN/ {n++} END {print n + 0}' dynamics.dat")) > 0) {
    t3 = TAX[3]
    plot "dynamics.dat" using 3:10 with points pt 7 ps 1.4 title "ours", \
         (t3 == t3 ? t3 * exp(0.85 * (x - 3)) : 1/0) with lines dt 2 lc rgb "grey40" title "paper: {/Symbol \265} exp(0.85 {/Symbol d}x_0/a)"
  } else { set label 1 "no runs yet" at graph 0.5, 0.5 center; plot [0:1][1:10] 2 notitle; unset label 1 }
  unset logscale y
  do for [p = 2:3] {
    set output "fig15".word("a b c", p).".".ext
    # (not word() of one string: "{/Symbol d}x/a" holds a space, and its first
    # half opened the Symbol font for the rest of the title)
    lab = p == 2 ? "z_{lag}/h" : "{/Symbol d}x/a"
    set title "Fig. 15(".word("a b c", p)."): ".lab." against t - t_{ax} (tier ".res.")"
    set xlabel "(t - t_{ax}) / t_{ad}"; set ylabel lab
    files = ""; ks = ""
    do for [d = 3:11] {
      f = "pair_dx".d."/pair.dat"
      if (ok(f) && TAX[d] == TAX[d]) { files = files." ".f; ks = ks." ".d }
    }
    if (words(files) > 0) {
      plot for [i = 1:words(files)] word(files, i) using ($1 - TAX[int(word(ks, i))]):(p == 2 ? $4 : $2) with lines lw 2 \
           lc rgb word(cols, int(word(ks, i)) - 2) title "{/Symbol d}x_0 = ".word(ks, i)."a"
    } else { set label 1 "no runs yet" at graph 0.5, 0.5 center; plot [0:1][0:1] 2 notitle; unset label 1 }
  }
}
