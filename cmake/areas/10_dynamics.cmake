# The dynamics core has no node; its benchmark only.
pivot_add_bench(dynamics bench/bench_dynamics.cpp)
