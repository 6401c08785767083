// The clock of the Node benchmarks of the area entries (track_bench.mjs,
// rigid_bench.mjs): CPU time of this process (process.cpuUsage — the machine
// is shared, and time spent descheduled is nobody's kernel), median of runs.

/** The median CPU milliseconds of `reps` runs of f (after `warmUp` untimed runs). */
export function cpuMs(f, reps, warmUp = 0) {
  for (let r = 0; r < warmUp; ++r) f();
  const runs = [];
  for (let r = 0; r < reps; ++r) {
    const start = process.cpuUsage();
    f();
    const d = process.cpuUsage(start);
    runs.push((d.user + d.system) / 1000);
  }
  runs.sort((a, b) => a - b);
  return runs[reps >> 1];
}
