'use strict';
// Micro benchmark of the behaviour language's machine: actions per second of machine.next()
// on the thesis's evolved programs and the hand-written examples, with a trivial sensor, so the
// figure is the interpreter's own cost (the simulator must afford >= 10,000 episodes of 300 steps/s).
const fs = require('fs');
const path = require('path');
const { parse, compile, createMachine } = require('../../lang');

const EXAMPLES = path.join(__dirname, '..', '..', 'examples');
const PROGRAMS = ['maze1-solution.txt', 'maze3-solution.txt', 'listing-5-7.txt', 'subsumption-roamer.txt', 'line-follower.txt'];
const EPISODE_STEPS = 300;

// Answers alternate so both branches of every condition run; no allocation, no randomness.
function makeSense() {
  let tick = 0;
  return (name) => {
    tick = (tick + 1) & 7;
    if (name === 'colour') return tick < 4 ? 'green' : 'white';
    if (name === 'distance') return tick * 20;
    return tick < 3;
  };
}

const { cpuSeconds } = require('../measure');

function measure(compiled, episodes) {
  const machine = createMachine(compiled, { sense: makeSense(), random: Math.random });
  let sink = 0;
  const start = process.cpuUsage();
  for (let e = 0; e < episodes; e++) {
    machine.reset();
    for (let s = 0; s < EPISODE_STEPS; s++) sink += machine.next().name.length;
  }
  const seconds = cpuSeconds(start);
  if (sink === 0) throw new Error('benchmark produced no actions');
  return (episodes * EPISODE_STEPS) / seconds;
}

// The same machine gives very different figures under load, so each result is also given in
// units of a fixed reference loop (one typed-array add) timed in this process.
function referenceLoopNs(iterations) {
  const cells = new Float64Array(16);
  const start = process.cpuUsage();
  for (let i = 0; i < iterations; i++) cells[i & 15] += i;
  const ns = (cpuSeconds(start) * 1e9) / iterations;
  if (cells[3] === 0) throw new Error('reference loop did not run');
  return ns;
}

async function run({ quick, log }) {
  const episodes = quick ? 2000 : 20000;
  const reference = referenceLoopNs(quick ? 2e7 : 2e8);
  log(`reference loop ${reference.toFixed(2)} ns/iteration (figures below also in these units)`);
  const programs = {};
  for (const file of PROGRAMS) {
    const compiled = compile(parse(fs.readFileSync(path.join(EXAMPLES, file), 'utf8'), { source: file }));
    measure(compiled, Math.ceil(episodes / 10)); // warm up the JIT
    const actionsPerSecond = measure(compiled, episodes);
    const ns = 1e9 / actionsPerSecond;
    programs[file.replace(/\.txt$/, '')] = { actionsPerSecond: Math.round(actionsPerSecond), nsPerAction: +ns.toFixed(1), referenceLoops: +(ns / reference).toFixed(1) };
    log(`${file.padEnd(24)} ${(actionsPerSecond / 1e6).toFixed(1)} M actions/s  ${ns.toFixed(1)} ns/action  = ${(ns / reference).toFixed(1)} reference loops`);
  }
  const text = fs.readFileSync(path.join(EXAMPLES, 'maze1-solution.txt'), 'utf8');
  const rounds = quick ? 500 : 5000;
  const start = process.cpuUsage();
  for (let i = 0; i < rounds; i++) createMachine(compile(parse(text)), { sense: makeSense() });
  const compilesPerSecond = rounds / cpuSeconds(start);
  log(`parse+compile+createMachine (Maze I) ${Math.round(compilesPerSecond)} /s`);
  // The same-run baseline is the reference loop: each program's referenceLoops is its ratio to it.
  const baseline = { name: 'reference loop (one typed-array add)', perSecond: Math.round(1e9 / reference) };
  return { referenceLoopNs: +reference.toFixed(2), baseline, programs, parseCompilePerSecond: Math.round(compilesPerSecond) };
}

module.exports = { key: 'language', title: 'Behaviour language machine', run };
