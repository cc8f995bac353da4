# Benchmarks come with the issues that set speed goals.
