# benchmarks land later
