'use strict';
// What the benchmark parts measure with: this process's CPU time (on a shared machine other
// work inflates wall time, not this), a whole child process's CPU and wall time, and the
// standard jobs they share.
const path = require('path');
const fs = require('fs');
const os = require('os');
const { execFileSync } = require('child_process');

/** CPU seconds (user + system) this process has used, or used since `since` (a process.cpuUsage()). */
function cpuSeconds(since) {
  const used = process.cpuUsage(since);
  return (used.user + used.system) / 1e6;
}

/**
 * One whole process, as a user starts it: its CPU seconds (user + system, all threads: the
 * shell's children times), its wall seconds and its stdout. A process that exits non-zero throws
 * (execFileSync), so a failing command is never timed as if it had answered.
 */
function timeProcess(argv, env = process.env) {
  const out = path.join(os.tmpdir(), `evobot-bench-${process.pid}.out`);
  const started = process.hrtime.bigint();
  let times;
  try {
    times = execFileSync('bash', ['-c', '"$@" > "$OUT" 2> "$OUT.err"; status=$?; times; exit $status', 'bash', ...argv], { env: { ...env, OUT: out }, encoding: 'utf8' });
  } catch (err) {
    throw new Error(`${argv.join(' ')} exited ${err.status}: ${fs.readFileSync(`${out}.err`, 'utf8').trim()}`);
  } finally {
    fs.rmSync(`${out}.err`, { force: true });
  }
  const wall = Number(process.hrtime.bigint() - started) / 1e9;
  const [, children] = times.trim().split('\n');
  const [user, system] = children.trim().split(/\s+/).map((t) => {
    const [, m, s] = /^(\d+)m([\d.]+)s$/.exec(t);
    return Number(m) * 60 + Number(s);
  });
  const stdout = fs.readFileSync(out, 'utf8');
  fs.unlinkSync(out);
  return { cpu: user + system, wall, stdout };
}

// The Santa Fe standard job of issue 16: O'Neill & Ryan's grammar, population 500, 50
// generations, 615 steps (the libGE / GE papers' budget), seed 1; GA settings the defaults.
const SANTA_FE_JOB = { grammar: 'santa-fe', population: 500, generations: 50, steps: 615, seed: 1 };

module.exports = { cpuSeconds, timeProcess, SANTA_FE_JOB };
