'use strict';
// The GA engine (jGE's semantics, docs/evolver.md): independent runs, steady-state replacement
// with a generation gap, roulette or tournament selection, one-point crossover, point mutation,
// a phenotype cache. Fitness comes from an injected async `evaluate(jobs)`, so the same
// engine runs with the simulator, a worker pool, or a stand-in in tests.
const { mapGenome } = require('./mapper');
const { createRandom, deriveSeed } = require('./random');
const { initialGenomes } = require('./init');
const { createSelector, crossover, mutate, duplicateAndPrune } = require('./operators');
const { createTopCollector } = require('./top');

// Lets queued events (a Ctrl-C, a worker's 'cancel' message) in between generations: an
// in-thread evaluation resolves at once, so without this the search would never let them run.
// Browsers have no setImmediate, and their setTimeout(0) waits at least 4 ms once timers nest
// (each generation's yield is set from the last one's task): 50 generations lost 0.4 s, more
// than a small job's whole search. A message on a MessageChannel is queued without that floor.
function channelYield() {
  const channel = new MessageChannel();
  const waiting = [];
  channel.port1.onmessage = () => waiting.shift()();
  return () => new Promise((resolve) => {
    waiting.push(resolve);
    channel.port2.postMessage(null);
  });
}

function makeYield() {
  if (typeof setImmediate === 'function') return () => new Promise((resolve) => setImmediate(resolve));
  if (typeof MessageChannel === 'function') return channelYield();
  return () => new Promise((resolve) => setTimeout(resolve, 0));
}

const yieldToEventLoop = makeYield();

const byFitness = (a, b) => (a.fitness === null ? (b.fitness === null ? 0 : 1) : b.fitness === null ? -1 : b.fitness - a.fitness);

// An individual keeps its derivation's terminals until it is evaluated: the evaluator builds
// the program from them instead of re-reading the phenotype's text.
function makeIndividual(grammar, genome, s) {
  const m = mapGenome(grammar, genome, { maxWraps: s.maxWraps, consumeUnit: s.consumeUnit, withTerminals: true });
  return { genome, phenotype: m.phenotype, used: m.used, fitness: null, terminals: m.valid ? m.terminals : null };
}

/**
 * Evaluates the valid individuals not yet known: each distinct new phenotype is evaluated
 * once, in population order, so results never depend on how the jobs are spread over workers.
 */
async function evaluatePopulation(individuals, ctx, generation) {
  const jobs = [];
  const waiting = new Map();
  individuals.forEach((ind, index) => {
    const terminals = ind.terminals;
    ind.terminals = null;
    if (ind.phenotype === null) return;
    const known = ctx.cache ? ctx.cache.get(ind.phenotype) : undefined;
    if (known !== undefined) { ind.fitness = known; return; }
    if (waiting.has(ind.phenotype)) { waiting.get(ind.phenotype).push(ind); return; }
    waiting.set(ind.phenotype, [ind]);
    jobs.push({ phenotype: ind.phenotype, seed: deriveSeed(ctx.seed, ctx.run, generation, index), terminals });
  });
  if (jobs.length === 0) return;
  const results = await ctx.evaluate(jobs, { run: ctx.run, generation });
  jobs.forEach((job, k) => {
    const r = results[k];
    if (r && r.invalid) { // e.g. a phenotype the behaviour language refuses: treated like a failed mapping
      if (ctx.cache) ctx.cache.set(job.phenotype, null);
      return;
    }
    if (!r || typeof r.fitness !== 'number' || !Number.isFinite(r.fitness)) {
      const err = new Error(`the fitness function returned ${r && r.fitness} (not a finite number) for the program: ${job.phenotype}`);
      err.userFacing = true;
      throw err;
    }
    for (const ind of waiting.get(job.phenotype)) ind.fitness = r.fitness;
    if (ctx.cache) ctx.cache.set(job.phenotype, r.fitness);
    ctx.top.offer({ phenotype: job.phenotype, fitness: r.fitness, key: r.key });
    ctx.bottom.offer({ phenotype: job.phenotype, fitness: -r.fitness, key: r.key });
  });
  ctx.evaluations += jobs.length;
}

function populationStats(population) {
  let best = null;
  let sum = 0;
  let valid = 0;
  for (const ind of population) {
    if (ind.fitness === null) continue;
    valid++;
    sum += ind.fitness;
    if (best === null || ind.fitness > best.fitness) best = ind;
  }
  return { best, mean: valid ? sum / valid : null, invalid: population.length - valid };
}

/** Offspring per generation: ⌈G·n⌉ rounded up to even, leaving room for the elites. */
function offspringCount(s) {
  let k = Math.ceil(s.generationGap * s.population - 1e-9);
  if (k % 2 === 1) k++;
  return Math.max(0, Math.min(k, s.population - s.elitism));
}

function breed(population, count, s, grammar, random) {
  const select = createSelector(population, s, random);
  const children = [];
  while (children.length < count) {
    const a = select();
    const b = select();
    let genomes = random.next() < s.crossover ? crossover(a, b, random) : [a.genome.slice(), b.genome.slice()];
    genomes = genomes.map((g) => mutate(g.length > s.maxGenomeLength ? g.slice(0, s.maxGenomeLength) : g, s.mutation, random, s));
    for (const g of genomes) {
      if (children.length === count) break;
      const child = makeIndividual(grammar, g, s);
      child.genome = duplicateAndPrune(child.genome, child.used, s, random);
      children.push(child);
    }
  }
  return children;
}

/**
 * Runs every run of the search.
 * @param {import('./grammar').Grammar} grammar
 * @param {Object} s resolved settings (settings.js)
 * @param {{evaluate: function(jobs, {run, generation}): Promise<{fitness, key?, visits?}[]>,
 *   onProgress?: function(event), signal?: {aborted: boolean}, clock?: function(): number,
 *   seedGenomes?: number[][]}} hooks
 */
async function runSearch(grammar, s, { evaluate, onProgress = () => {}, signal, clock = Date.now, seedGenomes = [] }) {
  const started = clock();
  const top = createTopCollector(s.top);
  const bottom = createTopCollector(s.top); // the least interesting, for galleries that contrast both ends
  const history = [];
  const runs = [];
  let evaluations = 0;
  let cancelled = false;
  let best = null;
  // Fitness is a pure function of the program, so one cache serves every run: a program is
  // simulated once per search, and runs still evolve independently.
  const cache = s.cache ? new Map() : null;
  for (let run = 0; run < s.runs && !cancelled; run++) {
    const random = createRandom(deriveSeed(s.seed, run));
    const ctx = { evaluate, run, seed: s.seed, top, bottom, cache, evaluations: 0 };
    const mapOnly = (genome) => mapGenome(grammar, genome, s).phenotype;
    // Programs given to start from (reverse-mapped) take the first places of every run's population.
    const genomes = initialGenomes(grammar, random, s, s.population, mapOnly);
    seedGenomes.slice(0, s.population).forEach((g, i) => { genomes[i] = g.slice(); });
    let population = genomes.map((g) => makeIndividual(grammar, g, s));
    let runBest = null;
    for (let generation = 0; generation <= s.generations; generation++) {
      if (generation > 0) {
        const k = offspringCount(s);
        const survivors = population.slice().sort(byFitness).slice(0, s.population - k);
        const children = breed(population, k, s, grammar, random);
        await evaluatePopulation(children, ctx, generation);
        population = survivors.concat(children);
      } else {
        await evaluatePopulation(population, ctx, generation);
      }
      const stats = populationStats(population);
      if (stats.best && (!runBest || stats.best.fitness > runBest.fitness)) {
        runBest = { phenotype: stats.best.phenotype, genome: stats.best.genome.slice(), fitness: stats.best.fitness, run, generation };
      }
      const entry = { run, generation, best: stats.best ? stats.best.fitness : null, mean: stats.mean, invalid: stats.invalid };
      history.push(entry);
      onProgress({
        type: 'generation', ...entry, evaluations: evaluations + ctx.evaluations,
        elapsed: (clock() - started) / 1000, bestPhenotype: runBest ? runBest.phenotype : null,
      });
      await yieldToEventLoop();
      if (signal && signal.aborted) { cancelled = true; break; }
    }
    evaluations += ctx.evaluations;
    runs.push({ run, best: runBest, evaluations: ctx.evaluations });
    if (runBest && (!best || runBest.fitness > best.fitness)) best = runBest;
    onProgress({ type: 'run', run, best: runBest, evaluations });
  }
  return {
    best, runs, history, evaluations, cancelled,
    seconds: (clock() - started) / 1000,
    top: top.list().map(({ phenotype, fitness }) => ({ phenotype, fitness })),
    bottom: bottom.list().map(({ phenotype, fitness }) => ({ phenotype, fitness: -fitness })),
  };
}

module.exports = { runSearch, offspringCount, yieldToEventLoop };
