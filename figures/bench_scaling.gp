# Cost against N: ns per particle-step (left) and bytes per pebble (right)
# from bench/run_scaling.sh (make bench). Flat lines mean cost linear in N.
load "figures/common.gp"
system("mkdir -p ".out."/figures")
name = "bench_scaling"; load "figures/output.gp"
f = out."/bench/scaling.dat"
set title "Cost against system size (σ = 2, Θ = 0.083, dt = 10^{-6} s, one core)"
set logscale x; set xlabel "pebbles N"; set xrange [50:200000]
set ylabel "ns per particle-step"; set yrange [0:*]
set y2label "bytes per pebble"; set y2tics; set logscale y2; set y2range [100:1e5]; set ytics nomirror
set key below
plot f u 1:2:6:7 w yerrorlines ls 1 t "ns per particle-step (full physics; median, range of 3 passes)", \
     f u 1:3 axes x1y2 w lp ls 2 t "state bytes per pebble", \
     f u 1:4 axes x1y2 w lp ls 3 dt 2 t "peak RSS per pebble (process, incl. binary)"
