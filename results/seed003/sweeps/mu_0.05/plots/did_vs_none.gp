set terminal pngcairo size 1000,420
set output 'did_vs_none.png'
set datafile separator ','
set termoption noenhanced
set title 'DiD of tau/P: (fastest - slowest rate) minus that of none, +-2 SE over packings'
set ylabel 'DiD tau/P'
set xtics rotate by -45 font ',8'
set grid ytics
set arrow from graph 0, first 0.03 to graph 1, first 0.03 nohead dt 2
set arrow from graph 0, first -0.03 to graph 1, first -0.03 nohead dt 2
set arrow from graph 0, first 0 to graph 1, first 0 nohead
plot 'did_vs_none.csv' every ::1 u 1:2:3:xtic(4) w yerrorbars pt 7 lw 2 notitle
