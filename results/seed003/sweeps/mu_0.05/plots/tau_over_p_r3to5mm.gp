set terminal pngcairo size 360,300
set output 'tau_over_p_r3to5mm.png'
set datafile separator ','
set termoption noenhanced
set xtics 0.12
set xrange [0:0.6]
set multiplot layout 1,1 title 'tau/P vs shear strain, r3to5mm PSD: mean and +-1 sd over packings, one line per rate'
set xlabel 'gamma'
set ylabel 'tau/P'
set key bottom right font ',8'
set title 'epsd' font ',9'
plot 'band_r3to5mm_epsd_r0.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 1 notitle, 'band_r3to5mm_epsd_r0.csv' every ::1 u 1:2 w l lw 2 lc 1 title 'I = 0.001', 'band_r3to5mm_epsd_r1.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 2 notitle, 'band_r3to5mm_epsd_r1.csv' every ::1 u 1:2 w l lw 2 lc 2 title 'I = 0.002'
unset multiplot
