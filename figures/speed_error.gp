# Speed against error: wall time of a 12 s run against the relative deviation
# of Phi_E (the most sensitive observable) from the reference, per knob; error
# bars are one combined statistical standard error (the band to beat).
load "figures/common.gp"
set output out."/figures/speed_error.png"
set title "Speed against error (Θ = 0.083): |ΔΦ_E| / Φ_E against wall time\nerror bars: statistical standard error from 2 seeds"
set logscale xy; set xlabel "wall time of a 12 s run (s, one core)"; set ylabel "|relative deviation| of Φ_E"
set key top right; set yrange [1e-4:1]
dt = out."/speed/dt_scan.dat"; k1 = out."/speed/k_scan.dat"; k2 = out."/speed/k_scan_dense.dat"
plot dt index 0 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 1 t "time step, σ = 0.6", \
     dt index 1 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 2 t "time step, σ = 2", \
     k1 index 0 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 3 t "stiffness (e held), σ = 0.6", \
     k2 index 0 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 4 t "stiffness (e held), σ = 2"
