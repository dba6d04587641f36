'use strict';
// Random search, the thesis's "Interesting-Behaviours" model: N random programs from a grammar,
// or N random settings of one program's turn angles, each run once and ranked by fitness
// (codelength by default), keeping the top-N (and bottom-N) distinct behaviours. With
// `varyStart` the start pose is one more random setting: each sample runs from a pose drawn
// from the first arena's.
const lang = require('../lang');
const { resolveSettings } = require('./settings');
const { resolveFitnessSpec } = require('./fitness');
const { mapGenome } = require('./mapper');
const { initialGenomes } = require('./init');
const { createTopCollector } = require('./top');
const { yieldToEventLoop } = require('./ga');
const { createPool } = require('./pool');
const { createRandom, deriveSeed } = require('./random');
const { resolveGrammar, resolveWorkers, withVisits } = require('./evolve');
const { SettingsError } = require('./errors');
const { getArena } = require('../sim/arenas');

const OWN_KEYS = ['grammar', 'program', 'samples', 'angleRange', 'varyStart', 'fitness', 'workers', 'batch'];

/** The turn actions of a program whose angle is a literal number: the parameters to vary. */
function angleSlots(program) {
  const slots = [];
  const walk = (node) => {
    if (!node || typeof node !== 'object') return;
    if (Array.isArray(node)) { node.forEach(walk); return; }
    if (node.type === 'Action' && (node.name === 'left' || node.name === 'right') && node.arg && node.arg.type === 'Number') slots.push(node.arg);
    for (const key of ['body', 'procedures', 'then', 'else']) if (node[key]) walk(node[key]);
  };
  walk(program);
  return slots;
}

function programSampler(text, [lo, hi]) {
  const program = lang.parse(text, { source: 'program' });
  const slots = angleSlots(program);
  if (slots.length === 0) throw new SettingsError('program', 'has no turn with a number angle (such as `left 30`) to vary');
  return (random) => {
    for (const slot of slots) slot.value = random.between(lo, hi);
    return lang.print(program);
  };
}

function grammarSampler(grammar, s) {
  return (random) => {
    const [genome] = initialGenomes(grammar, random, s, 1, (g) => mapGenome(grammar, g, s).phenotype);
    return mapGenome(grammar, genome, s).phenotype;
  };
}

function resolveRange(range = [1, 360]) {
  const ok = Array.isArray(range) && range.length === 2 && range.every(Number.isInteger) && range[0] <= range[1];
  if (!ok) throw new SettingsError('angleRange', `must be [lo, hi] whole numbers with lo <= hi, got ${JSON.stringify(range)}`);
  return range;
}

/** Draws a sample's start pose (an index into the first arena's), or undefined when not varied. */
function startDrawer(varyStart = false, spec) {
  if (typeof varyStart !== 'boolean') throw new SettingsError('varyStart', `must be true or false, got ${JSON.stringify(varyStart)}`);
  if (!varyStart) return () => undefined;
  const first = typeof spec.arenas[0] === 'string' ? getArena(spec.arenas[0]) : spec.arenas[0];
  if (first.start.length < 2) throw new SettingsError('varyStart', `needs an arena with several start poses; '${first.name}' has one`);
  return (random) => random.int(first.start.length);
}

/**
 * @param {Object} settings {grammar | program, samples, angleRange, varyStart, fitness, workers, top, seed,
 *   and the mapping settings (minLength, maxLength, maxWraps, initialisation, ...)}
 * @param {Object} hooks {onProgress, signal, makePool, clock, visits: as evolve's}
 */
async function explore(settings, { onProgress = () => {}, signal, makePool = createPool, clock = Date.now, visits = true } = {}) {
  const started = clock();
  const s = resolveSettings(Object.fromEntries(Object.entries(settings).filter(([k]) => !OWN_KEYS.includes(k))));
  const samples = settings.samples === undefined ? 1000 : settings.samples;
  if (!Number.isInteger(samples) || samples < 1 || samples > 10000000) throw new SettingsError('samples', `must be a whole number in [1, 10000000], got ${JSON.stringify(samples)}`);
  if ((settings.grammar === undefined) === (settings.program === undefined)) throw new SettingsError('grammar', 'give exactly one of grammar or program');
  const sample = settings.program !== undefined
    ? programSampler(settings.program, resolveRange(settings.angleRange))
    : grammarSampler(resolveGrammar(settings.grammar), s);
  const spec = resolveFitnessSpec({ kind: 'codelength', arenas: ['colour'], ...(settings.fitness || {}) });
  const drawStart = startDrawer(settings.varyStart, spec);
  const pool = await makePool({ workers: resolveWorkers(settings.workers), fitness: spec });
  const top = createTopCollector(s.top);
  const bottom = createTopCollector(s.top);
  const seen = new Set();
  const random = createRandom(deriveSeed(s.seed, 0xe4));
  const batch = settings.batch || 256;
  let evaluations = 0;
  let invalid = 0;
  let done = 0;
  let cancelled = false;
  try {
    while (done < samples) {
      const jobs = [];
      for (; done < samples && jobs.length < batch; done++) {
        const phenotype = sample(random);
        if (phenotype === null) { invalid++; continue; }
        const start = drawStart(random);
        const id = start === undefined ? phenotype : `${start} ${phenotype}`;
        if (seen.has(id)) continue; // the same program (from the same pose) twice is the same behaviour
        seen.add(id);
        jobs.push(start === undefined ? { phenotype } : { phenotype, start });
      }
      const results = await pool.evaluate(jobs);
      results.forEach((r, k) => {
        if (r.invalid) { invalid++; return; }
        const { phenotype, start } = jobs[k];
        top.offer({ phenotype, start, fitness: r.fitness, key: r.key });
        bottom.offer({ phenotype, start, fitness: -r.fitness, key: r.key });
      });
      evaluations += jobs.length;
      const best = top.list()[0];
      await yieldToEventLoop();
      onProgress({ type: 'explore', done, samples, evaluations, invalid, elapsed: (clock() - started) / 1000, best: best ? best.fitness : null, bestPhenotype: best ? best.phenotype : null });
      if (signal && signal.aborted) { cancelled = true; break; }
    }
  } finally {
    await pool.close();
  }
  const list = (c, sign) => c.list().map(({ phenotype, fitness, start }) => ({ phenotype, fitness: sign * fitness, ...(start === undefined ? {} : { start }) }));
  return {
    samples: done, evaluations, invalid, cancelled, seconds: (clock() - started) / 1000,
    ...withVisits({ top: list(top, 1), bottom: list(bottom, -1) }, spec, visits),
  };
}

module.exports = { explore, angleSlots };
