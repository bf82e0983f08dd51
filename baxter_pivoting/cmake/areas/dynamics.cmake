# Dynamics: no node of its own (the planner, estimator and simulator share it); its benchmark.
pivot_add_bench(dynamics bench/bench_dynamics.cpp)
