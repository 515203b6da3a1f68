# Speed against error: wall time of a 12 s run against the relative deviation
# of Phi_E (the most sensitive observable) from the reference, per knob; error
# bars are one combined statistical standard error (the band to beat).
load "figures/common.gp"
name = "speed_error"; load "figures/output.gp"
set title "Speed against error (Θ = 0.083): |ΔΦ_E| / Φ_E against wall time of one run\nerror bars: statistical standard error from 2 seeds"
set logscale xy; set xlabel "wall time of one run (s, one core; 12 s runs except the run-length knob)"; set ylabel "|relative deviation| of Φ_E"
set key below maxrows 5; set yrange [1e-4:1]; set size ratio 0.55
dt = out."/speed/dt_scan.dat"; k1 = out."/speed/k_scan.dat"; k2 = out."/speed/k_scan_dense.dat"
rl = out."/speed/run_length.dat"; tr = out."/speed/transient_scan.dat"; bx = out."/speed/box_scan.dat"
plot dt index 0 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 1 t "time step, σ = 0.6", \
     dt index 1 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 2 t "time step, σ = 2", \
     k1 index 0 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 3 t "stiffness (e held), σ = 0.6", \
     k2 index 0 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 4 t "stiffness (e held), σ = 2", \
     rl index 0 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 5 t "run length (dt 5e-6), σ = 0.6", \
     rl index 1 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 6 t "run length (dt 5e-6), σ = 2", \
     tr index 1 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 1 dt 2 t "transient at 12 s (dt 5e-6), σ = 2", \
     bx index 0 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 3 dt 2 t "box size (dt 5e-6), σ = 0.6", \
     bx index 1 u 2:(abs($6) > 1e-6 ? abs($6) : 1e-4):7 w yerrorlines ls 4 dt 2 t "box size (dt 5e-6), σ = 2"
