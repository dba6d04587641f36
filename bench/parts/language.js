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

function measure(compiled, episodes) {
  const machine = createMachine(compiled, { sense: makeSense(), random: Math.random });
  let sink = 0;
  const start = process.hrtime.bigint();
  for (let e = 0; e < episodes; e++) {
    machine.reset();
    for (let s = 0; s < EPISODE_STEPS; s++) sink += machine.next().name.length;
  }
  const seconds = Number(process.hrtime.bigint() - start) / 1e9;
  if (sink === 0) throw new Error('benchmark produced no actions');
  return (episodes * EPISODE_STEPS) / seconds;
}

async function run({ quick, log }) {
  const episodes = quick ? 2000 : 20000;
  const programs = {};
  for (const file of PROGRAMS) {
    const compiled = compile(parse(fs.readFileSync(path.join(EXAMPLES, file), 'utf8'), { source: file }));
    measure(compiled, Math.ceil(episodes / 10)); // warm up the JIT
    const actionsPerSecond = measure(compiled, episodes);
    programs[file.replace(/\.txt$/, '')] = { actionsPerSecond: Math.round(actionsPerSecond), nsPerAction: +(1e9 / actionsPerSecond).toFixed(1) };
    log(`${file.padEnd(24)} ${(actionsPerSecond / 1e6).toFixed(1)} M actions/s  (${(1e9 / actionsPerSecond).toFixed(1)} ns/action)`);
  }
  const text = fs.readFileSync(path.join(EXAMPLES, 'maze1-solution.txt'), 'utf8');
  const rounds = quick ? 500 : 5000;
  const start = process.hrtime.bigint();
  for (let i = 0; i < rounds; i++) createMachine(compile(parse(text)), { sense: makeSense() });
  const compilesPerSecond = rounds / (Number(process.hrtime.bigint() - start) / 1e9);
  log(`parse+compile+createMachine (Maze I) ${Math.round(compilesPerSecond)} /s`);
  return { programs, parseCompilePerSecond: Math.round(compilesPerSecond) };
}

module.exports = { key: 'language', title: 'Behaviour language machine', run };
