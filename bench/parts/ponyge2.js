'use strict';
// The Santa Fe standard job (bench/measure.js) against PonyGE2 itself: the same grammar,
// population, generations, step budget and seed, PonyGE2's own search loop with a Santa Fe
// fitness that eats exactly the food ours counts (bench/ponyge2/santa_fe_ant.py, checked here
// first). Figure: evaluations per CPU second of the whole search, ours after a JIT warm-up
// (another seed), counting only behaviours actually simulated (the phenotype cache's hits are
// not evaluations), PonyGE2's every valid individual it evaluates (its default, no cache);
// beside it, the whole search's CPU time against theirs, which counts nothing.
// Ours runs before and after PonyGE2, so both see the same drift in the machine's load.
// PonyGE2 lives under the gitignored bench/.ponyge2/ (bench/ponyge2/setup.sh); without it,
// or without Python, the row is skipped and says so.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { execFileSync } = require('child_process');
const { evolve } = require('../../evolver/evolve');
const { loadGrammar, GRAMMARS_DIR } = require('../../evolver/files-node');
const { createFitness } = require('../../evolver/fitness');
const { getArena } = require('../../sim/arenas');
const { cpuSeconds, SANTA_FE_JOB } = require('../measure');

const HOME = path.join(__dirname, '..', '.ponyge2');
const CHECKOUT = process.env.PONYGE2_DIR || path.join(HOME, 'PonyGE2');
const PYTHON = process.env.PONYGE2_PYTHON || path.join(HOME, 'venv', 'bin', 'python');
const RUNNER = path.join(__dirname, '..', 'ponyge2', 'run_santa_fe.py');
const TARGET = 40;
const CHECK_PROGRAMS = [
  'ifelse food-ahead? [ move ] [ left ifelse food-ahead? [ move ] [ right ] right ifelse food-ahead? [ move ] [ left ] move ]',
  'move', 'left right',
  'ifelse food-ahead? [ move ] [ right ] move ifelse food-ahead? [ ifelse food-ahead? [ left ] [ move ] ] [ right ]',
];

function missing() {
  if (!fs.existsSync(path.join(CHECKOUT, 'src', 'ponyge.py'))) return `no PonyGE2 checkout at ${CHECKOUT}`;
  if (!fs.existsSync(PYTHON)) return `no Python for PonyGE2 at ${PYTHON}`;
  return null;
}

/** Runs the Python side on a job file; its last line of output is one JSON document. */
function ponyge(job, extra = []) {
  const file = path.join(os.tmpdir(), `evobot-ponyge2-${process.pid}.json`);
  fs.writeFileSync(file, JSON.stringify(job));
  try {
    const out = execFileSync(PYTHON, [RUNNER, CHECKOUT, file, ...extra], { encoding: 'utf8', maxBuffer: 1 << 24 });
    return JSON.parse(out.trim().split('\n').pop());
  } finally {
    fs.unlinkSync(file);
  }
}

async function ours(grammar, job, seed) {
  const started = cpuSeconds();
  const result = await evolve({
    grammar, population: job.population, generations: job.generations, seed,
    fitness: { kind: 'food', arenas: ['santa-fe'], steps: job.steps },
  });
  return { evaluations: result.evaluations, seconds: cpuSeconds() - started, best: result.best.fitness };
}

async function run({ quick, log }) {
  const job = { ...SANTA_FE_JOB, ...(quick ? { generations: 10 } : {}) };
  const why = missing();
  if (why) {
    log(`santa fe vs PonyGE2: skipped, ${why} (run bench/ponyge2/setup.sh once; PONYGE2_DIR / PONYGE2_PYTHON point elsewhere)`);
    return { skipped: why };
  }
  const arena = getArena('santa-fe');
  const pythonJob = {
    arena: { width: arena.width, height: arena.height, grid: arena.grid, start: arena.start },
    steps: job.steps, population: job.population, generations: job.generations, seed: job.seed,
    grammar: path.join(GRAMMARS_DIR, `${job.grammar}.bnf`), programs: CHECK_PROGRAMS,
  };
  const evaluate = createFitness({ kind: 'food', arenas: ['santa-fe'], steps: job.steps });
  const theirs = ponyge(pythonJob, ['--check']);
  const mine = CHECK_PROGRAMS.map((p) => evaluate(p).fitness);
  if (JSON.stringify(theirs) !== JSON.stringify(mine)) throw new Error(`PonyGE2's ant ate ${theirs}, ours ${mine}: not the same work`);

  const grammar = loadGrammar(job.grammar);
  await ours(grammar, job, job.seed + 1000); // JIT warm-up
  const before = await ours(grammar, job, job.seed);
  const baseline = ponyge(pythonJob);
  const after = await ours(grammar, job, job.seed);
  const product = { evaluations: before.evaluations, seconds: (before.seconds + after.seconds) / 2, best: before.best };
  product.perSecond = Math.round(product.evaluations / product.seconds);
  baseline.perSecond = Math.round(baseline.evaluations / baseline.seconds);
  const ratio = Number((product.perSecond / baseline.perSecond).toFixed(1));
  // The same search, start to end, in CPU time: no count of evaluations enters it, so the
  // phenotype cache (ours) against none (theirs) cannot make this figure.
  const wholeJobRatio = Number((baseline.seconds / product.seconds).toFixed(1));
  const what = `pop ${job.population} × ${job.generations} generations, ${job.steps} steps, seed ${job.seed}, O'Neill grammar`;
  log(`santa fe standard job (${what}): evobot ${product.evaluations} behaviours simulated in ${product.seconds.toFixed(2)} CPU s = ${product.perSecond}/s (best ${product.best} food)`);
  log(`  PonyGE2 (its search loop, every valid individual evaluated): ${baseline.evaluations} evaluations in ${baseline.seconds.toFixed(1)} CPU s = ${baseline.perSecond}/s (best ${baseline.best} food)`);
  log(`  evobot = ${ratio}× PonyGE2's evaluations per CPU second on the same job (ours count only behaviours simulated, a cache hit is none; target ≥ ${TARGET}×)`);
  log(`  whole job: evobot's search took ${product.seconds.toFixed(2)} CPU s, PonyGE2's ${baseline.seconds.toFixed(1)} CPU s = ${wholeJobRatio}× less CPU for the same search (mapping, breeding and every evaluation included on both sides)`);
  return { job, product, baseline: { name: 'PonyGE2 search loop, santa_fe_ant fitness', ...baseline }, ratio, wholeJobRatio, target: TARGET };
}

module.exports = { key: 'ponyge2', title: 'Santa Fe standard job: evobot vs PonyGE2 (evaluations per CPU second)', run };
