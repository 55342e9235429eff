// CPU time used by every Chromium process, from /proc (Linux): software WebGL runs on the CPU, so CPU per frame is a frame's real cost, less disturbed by other load than fps.
import { readdirSync, readFileSync } from 'node:fs';

/** Milliseconds of CPU (user + system) used so far by all processes whose command line names chromium. */
export function chromiumCpuMs(): number {
  let ticks = 0;
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      if (!readFileSync(`/proc/${d}/cmdline`, 'utf8').includes('chromium')) continue;
      const f = readFileSync(`/proc/${d}/stat`, 'utf8').split(') ')[1].split(' ');
      ticks += Number(f[11]) + Number(f[12]); // utime + stime
    } catch { /* the process ended */ }
  }
  return (ticks * 1000) / 100; // USER_HZ = 100 on Linux
}
