# Taylor deformation of a capsule in shear against the digitised Ramanujan &
# Pozrikidis (1998) curve at the same Ca.
# usage: gnuplot -e "datafile='out/demo/capsule0.csv'; reffile='data/reference/capsule_shear/ramanujan_pozrikidis_1998_ca0.1.csv'; outfile='out/demo/deformation.png'; label='Ca = 0.1'" deformation.gp
set datafile separator ","
set terminal pngcairo size 800,500 enhanced font ",11"
set output outfile
set title "Capsule in simple shear, ".label.": Taylor deformation"
set xlabel "strain {/Symbol g}' t"
set ylabel "D = (L - B)/(L + B)"
set key bottom right
set grid
plot datafile using 2:9 with lines lw 2 title "SoftPair (column 9: D)", \
     reffile using 1:2 with points pt 6 ps 1 title "Ramanujan and Pozrikidis (1998)"
