'use strict';
// Colour-arena episodes per second: 300-step episodes of thesis-style colour programs (listings
// 5.5 and 5.7 and Example 2 grammar mixes) through the evolver's fast path (createEvaluator),
// compared with the ~203 behaviours/s of the thesis's NetLogo runs (Table 5.2: 93,750 in 516.74 s
// is 181/s, 5,000 in 24.63 s is 203/s). The evaluator runs the same code as the replayed
// animation (runEpisode with trace), so the display-equals-score rule holds at this speed.
// Baseline, measured in the same run on the same programs and starts: the straightforward
// matter-js implementation (bench/baselines/colour-arena-matter.js: the engine stepped per move,
// Query.point and Query.ray for the sensors), which counts the same (tests/bench/).
const fs = require('fs');
const path = require('path');
const lang = require('../../lang');
const { createEvaluator } = require('../../sim/episode');
const { getArena } = require('../../sim/arenas');
const { createMatterEvaluator } = require('../baselines/colour-arena-matter');

const THESIS_PER_SECOND = 5000 / 24.63;
const STEPS = 300;
const SEEDS = [0, 1, 2, 3]; // the colour arena's four start poses
const ROUNDS_PER_CLOCK_READ = 8;
const EXAMPLES = path.join(__dirname, '..', '..', 'examples');
const MIXES = {
  'colour-ahead? 55 [left 75]': 'ifelse (colour-ahead? 55) [ left 75 ] [ forward ]',
  'Example 2 mix A': 'ifelse (ROBOT::COLOUR-AHEAD? 55) [ROBOT::LEFT 75] [ROBOT::FORWARD] ifelse (ROBOT::COLOUR-AHEAD? 15) [ROBOT::RIGHT 40] [ROBOT::FORWARD] ifelse (ROBOT::COLOUR-AHEAD? 95) [ROBOT::LEFT 20] [ROBOT::FORWARD]',
  'Example 2 mix B': 'ifelse (ROBOT::COLOUR-AHEAD? 35) [ROBOT::RIGHT 65] [ROBOT::FORWARD] ROBOT::FORWARD ifelse (ROBOT::COLOUR-AHEAD? 5) [ROBOT::LEFT 15] [ROBOT::FORWARD] ROBOT::RIGHT 05',
};

function programs() {
  const fromExamples = ['listing-5-5', 'listing-5-7'].map((name) => [name, fs.readFileSync(path.join(EXAMPLES, `${name}.txt`), 'utf8')]);
  return [...fromExamples, ...Object.entries(MIXES)].map(([name, text]) => ({ name, compiled: lang.compile(lang.parse(text, { source: name })) }));
}

const { cpuSeconds } = require('../measure');

/** Episodes (one per start, round and round) and the CPU and wall seconds they took. */
function timeEpisodes(evaluators, compiled, minSeconds) {
  let episodes = 0;
  const wallStart = process.hrtime.bigint();
  const cpuStart = process.cpuUsage();
  while (cpuSeconds(cpuStart) < minSeconds) {
    // Reading the CPU clock costs about a microsecond: read it every few rounds, not every round.
    for (let round = 0; round < ROUNDS_PER_CLOCK_READ; round += 1) {
      for (const evaluate of evaluators) {
        evaluate(compiled);
        episodes += 1;
      }
    }
  }
  return { episodes, cpu: cpuSeconds(cpuStart), wall: Number(process.hrtime.bigint() - wallStart) / 1e9 };
}

/** How many of the starts end in an extrapolated periodic tail. */
function cyclingStarts(compiled) {
  const observe = {};
  let cycles = 0;
  for (const seed of SEEDS) {
    createEvaluator({ arena: 'colour', steps: STEPS, seed, observe })(compiled);
    if (observe.cycle) cycles += 1;
  }
  return cycles;
}

/**
 * The product and the baseline on one program, in alternating slices: the load of a shared
 * machine drifts, and alternating lets both see the same drift, so their ratio stays steady.
 */
function measurePair(evaluators, baselines, compiled, { slices, productSeconds, baselineSeconds }) {
  const product = { episodes: 0, cpu: 0, wall: 0 };
  const baseline = { episodes: 0, cpu: 0 };
  for (let k = 0; k < slices; k += 1) {
    const p = timeEpisodes(evaluators, compiled, productSeconds);
    product.episodes += p.episodes;
    product.cpu += p.cpu;
    product.wall += p.wall;
    const b = timeEpisodes(baselines, compiled, baselineSeconds);
    baseline.episodes += b.episodes;
    baseline.cpu += b.cpu;
  }
  return { product, baseline };
}

async function run({ quick, log }) {
  const evaluators = SEEDS.map((seed) => createEvaluator({ arena: 'colour', steps: STEPS, seed }));
  const baselines = SEEDS.map((seed) => createMatterEvaluator({ arena: getArena('colour'), steps: STEPS, seed }));
  const list = programs();
  for (const { compiled } of list) for (let i = 0; i < 50; i += 1) evaluators.forEach((e) => e(compiled)); // warm the JIT
  for (const { compiled } of list) for (let i = 0; i < 3; i += 1) baselines.forEach((e) => e(compiled));
  let episodes = 0;
  let cpu = 0;
  let wall = 0;
  let baselineEpisodes = 0;
  let baselineCpu = 0;
  const perProgram = {};
  const programRatios = {};
  for (const { name, compiled } of list) {
    const { product: m, baseline: b } = measurePair(evaluators, baselines, compiled, quick
      ? { slices: 2, productSeconds: 0.1, baselineSeconds: 0.15 }
      : { slices: 10, productSeconds: 0.15, baselineSeconds: 0.15 });
    episodes += m.episodes;
    cpu += m.cpu;
    wall += m.wall;
    baselineEpisodes += b.episodes;
    baselineCpu += b.cpu;
    const perSecond = m.episodes / m.cpu;
    const ratio = Number((perSecond / (b.episodes / b.cpu)).toFixed(1));
    perProgram[name] = Math.round(perSecond);
    programRatios[name] = ratio;
    log(`  ${name.padEnd(28)} ${String(perProgram[name]).padStart(7)} episodes/s = ${String(ratio).padStart(5)}× baseline's ${Math.round(b.episodes / b.cpu)}/s  (periodic tail in ${cyclingStarts(compiled)} of ${SEEDS.length} starts)`);
  }
  const episodesPerSecond = Math.round(episodes / cpu);
  const ratioToThesis = Math.round((episodesPerSecond / THESIS_PER_SECOND) * 10) / 10;
  const baseline = { name: 'matter-js engine stepped per move, Query sensors', perSecond: Math.round(baselineEpisodes / baselineCpu) };
  const ratioToBaseline = Number((episodesPerSecond / baseline.perSecond).toFixed(1));
  log(`colour arena: ${episodesPerSecond} episodes/s of ${STEPS} steps per CPU second on one thread `
    + `(${Math.round(episodes / wall)}/s wall clock) = ${ratioToThesis}× the thesis's ${Math.round(THESIS_PER_SECOND)}/s; target ≥ 10,000/s`);
  log(`colour arena baseline (${baseline.name}): ${baseline.perSecond} episodes/s; product = ${ratioToBaseline}× baseline (same run, same programs)`);
  return {
    episodesPerSecond, ratioToThesis, wallEpisodesPerSecond: Math.round(episodes / wall), steps: STEPS, programs: perProgram,
    baseline, ratioToBaseline, programRatiosToBaseline: programRatios,
  };
}

module.exports = { key: 'colourArena', title: 'colour arena episodes (sim)', run, MIXES };
