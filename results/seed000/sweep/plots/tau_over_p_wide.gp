set terminal pngcairo size 1440,900
set output 'tau_over_p_wide.png'
set datafile separator ','
set termoption noenhanced
set xtics 0.1
set xrange [0:0.5]
set multiplot layout 3,4 title 'tau/P vs shear strain, wide PSD: mean and +-1 sd over packings, one line per rate'
set xlabel 'gamma'
set ylabel 'tau/P'
set key bottom right font ',8'
set title 'none' font ',9'
plot 'band_wide_none_r0.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 1 notitle, 'band_wide_none_r0.csv' every ::1 u 1:2 w l lw 2 lc 1 title 'I = 0.00025', 'band_wide_none_r1.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 2 notitle, 'band_wide_none_r1.csv' every ::1 u 1:2 w l lw 2 lc 2 title 'I = 0.00112', 'band_wide_none_r2.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 3 notitle, 'band_wide_none_r2.csv' every ::1 u 1:2 w l lw 2 lc 3 title 'I = 0.005'
set title 'M5 luding_spring' font ',9'
plot 'band_wide_luding_spring_r0.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 1 notitle, 'band_wide_luding_spring_r0.csv' every ::1 u 1:2 w l lw 2 lc 1 title 'I = 0.00025', 'band_wide_luding_spring_r1.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 2 notitle, 'band_wide_luding_spring_r1.csv' every ::1 u 1:2 w l lw 2 lc 2 title 'I = 0.00112', 'band_wide_luding_spring_r2.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 3 notitle, 'band_wide_luding_spring_r2.csv' every ::1 u 1:2 w l lw 2 lc 3 title 'I = 0.005'
set title 'M3 relative_constant_torque' font ',9'
plot 'band_wide_relative_constant_torque_r0.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 1 notitle, 'band_wide_relative_constant_torque_r0.csv' every ::1 u 1:2 w l lw 2 lc 1 title 'I = 0.00025', 'band_wide_relative_constant_torque_r1.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 2 notitle, 'band_wide_relative_constant_torque_r1.csv' every ::1 u 1:2 w l lw 2 lc 2 title 'I = 0.00112', 'band_wide_relative_constant_torque_r2.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 3 notitle, 'band_wide_relative_constant_torque_r2.csv' every ::1 u 1:2 w l lw 2 lc 3 title 'I = 0.005'
set title 'M1 spin_torque_total_force' font ',9'
plot 'band_wide_spin_torque_total_force_r0.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 1 notitle, 'band_wide_spin_torque_total_force_r0.csv' every ::1 u 1:2 w l lw 2 lc 1 title 'I = 0.00025', 'band_wide_spin_torque_total_force_r1.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 2 notitle, 'band_wide_spin_torque_total_force_r1.csv' every ::1 u 1:2 w l lw 2 lc 2 title 'I = 0.00112', 'band_wide_spin_torque_total_force_r2.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 3 notitle, 'band_wide_spin_torque_total_force_r2.csv' every ::1 u 1:2 w l lw 2 lc 3 title 'I = 0.005'
set title 'M2 spin_torque_elastic_force' font ',9'
plot 'band_wide_spin_torque_elastic_force_r0.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 1 notitle, 'band_wide_spin_torque_elastic_force_r0.csv' every ::1 u 1:2 w l lw 2 lc 1 title 'I = 0.00025', 'band_wide_spin_torque_elastic_force_r1.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 2 notitle, 'band_wide_spin_torque_elastic_force_r1.csv' every ::1 u 1:2 w l lw 2 lc 2 title 'I = 0.00112', 'band_wide_spin_torque_elastic_force_r2.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 3 notitle, 'band_wide_spin_torque_elastic_force_r2.csv' every ::1 u 1:2 w l lw 2 lc 3 title 'I = 0.005'
set title 'M4 kuhn_bagi_spring' font ',9'
plot 'band_wide_kuhn_bagi_spring_r0.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 1 notitle, 'band_wide_kuhn_bagi_spring_r0.csv' every ::1 u 1:2 w l lw 2 lc 1 title 'I = 0.00025', 'band_wide_kuhn_bagi_spring_r1.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 2 notitle, 'band_wide_kuhn_bagi_spring_r1.csv' every ::1 u 1:2 w l lw 2 lc 2 title 'I = 0.00112', 'band_wide_kuhn_bagi_spring_r2.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 3 notitle, 'band_wide_kuhn_bagi_spring_r2.csv' every ::1 u 1:2 w l lw 2 lc 3 title 'I = 0.005'
set title 'contact_point_spring' font ',9'
plot 'band_wide_contact_point_spring_r0.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 1 notitle, 'band_wide_contact_point_spring_r0.csv' every ::1 u 1:2 w l lw 2 lc 1 title 'I = 0.00025', 'band_wide_contact_point_spring_r1.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 2 notitle, 'band_wide_contact_point_spring_r1.csv' every ::1 u 1:2 w l lw 2 lc 2 title 'I = 0.00112', 'band_wide_contact_point_spring_r2.csv' every ::1 u 1:($2-$3):($2+$3) w filledcurves fs transparent solid 0.25 lc 3 notitle, 'band_wide_contact_point_spring_r2.csv' every ::1 u 1:2 w l lw 2 lc 3 title 'I = 0.005'
set multiplot next  # epsd: no finished cases
set multiplot next  # M3 (F_el) relative_constant_torque+elastic_force: no finished cases
set multiplot next  # epsd+elastic_force: no finished cases
unset multiplot
