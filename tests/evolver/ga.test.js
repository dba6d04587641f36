'use strict';
const { parseGrammar } = require('../../evolver/grammar');
const { runSearch, offspringCount } = require('../../evolver/ga');
const { resolveSettings } = require('../../evolver/settings');

// Stand-in fitness: how close the first digits come to a target number.
const INT = parseGrammar('<Int> ::= <Int><Digit> | <Digit>\n<Digit> ::= 0|1|2|3|4|5|6|7|8|9');
const closeness = async (jobs) => jobs.map((j) => ({ fitness: -Math.abs(Number(j.phenotype.slice(0, 9)) - 4242) }));

describe('runSearch', () => {
  test('improves on the initial population and reports per-generation history', async () => {
    const s = resolveSettings({ runs: 2, generations: 25, population: 60, seed: 11, initialisation: 'sensible' });
    const result = await runSearch(INT, s, { evaluate: closeness });
    expect(result.history).toHaveLength(2 * 26);
    const first = result.history[0].best;
    expect(result.best.fitness).toBeGreaterThan(first);
    expect(result.best.fitness).toBeGreaterThanOrEqual(-10);
    expect(result.runs.map((r) => r.run)).toEqual([0, 1]);
    for (const h of result.history) {
      expect(Number.isFinite(h.best) && Number.isFinite(h.mean)).toBe(true);
      expect(h.best).toBeGreaterThanOrEqual(h.mean);
    }
  });

  test('a seed fixes everything; another seed gives another search', async () => {
    const s = (seed) => resolveSettings({ runs: 1, generations: 10, population: 40, seed });
    const strip = (r) => ({ ...r, seconds: 0 });
    const a = await runSearch(INT, s(5), { evaluate: closeness });
    const b = await runSearch(INT, s(5), { evaluate: closeness });
    const c = await runSearch(INT, s(6), { evaluate: closeness });
    expect(strip(a)).toEqual(strip(b));
    expect(strip(c).history).not.toEqual(strip(a).history);
  });

  test('the phenotype cache evaluates each distinct program once per search', async () => {
    const seen = [];
    const evaluate = async (jobs) => { seen.push(...jobs.map((j) => j.phenotype)); return closeness(jobs); };
    const s = resolveSettings({ runs: 2, generations: 15, population: 50, seed: 2 });
    const result = await runSearch(INT, s, { evaluate });
    expect(new Set(seen).size).toBe(seen.length);
    expect(result.evaluations).toBe(seen.length);
  });

  test('invalid individuals are never evaluated and are counted', async () => {
    const evaluate = async (jobs) => jobs.map((j) => {
      expect(typeof j.phenotype).toBe('string');
      return { fitness: 1 };
    });
    // Even codons only choose <Int><Digit>, so short genomes with maxWraps 0 are often invalid.
    const s = resolveSettings({ runs: 1, generations: 2, population: 30, maxWraps: 0, minLength: 1, maxLength: 2, seed: 1 });
    const result = await runSearch(INT, s, { evaluate });
    expect(result.history[0].invalid).toBeGreaterThan(0);
  });

  test('cancellation stops after the current generation and keeps the best so far', async () => {
    const signal = { aborted: false };
    const events = [];
    const onProgress = (e) => { events.push(e); if (e.type === 'generation' && e.generation === 3) signal.aborted = true; };
    const s = resolveSettings({ runs: 3, generations: 50, population: 20, seed: 4 });
    const result = await runSearch(INT, s, { evaluate: closeness, onProgress, signal });
    expect(result.cancelled).toBe(true);
    expect(result.history).toHaveLength(4);
    expect(result.best).toMatchObject({ run: 0, phenotype: expect.any(String) });
    const gen = events.find((e) => e.type === 'generation');
    expect(gen).toEqual(expect.objectContaining({ run: 0, generation: 0, evaluations: expect.any(Number),
      elapsed: expect.any(Number), bestPhenotype: expect.any(String), invalid: expect.any(Number) }));
  });

  test('an AbortSignal fired by a timer stops an in-thread search (the engine yields to the event loop)', async () => {
    const controller = new AbortController();
    setTimeout(() => controller.abort(), 0);
    const s = resolveSettings({ runs: 1, generations: 100000, population: 10, seed: 1 });
    const result = await runSearch(INT, s, { evaluate: closeness, signal: controller.signal });
    expect(result.cancelled).toBe(true);
    expect(result.history.length).toBeLessThan(100);
  });

  test('without setImmediate (a browser, a Web Worker) it yields through a MessageChannel, not setTimeout (4 ms a yield once timers nest)', async () => {
    const realImmediate = global.setImmediate;
    const RealChannel = global.MessageChannel;
    let posted = 0;
    // A stand-in channel that delivers each message on a later turn, as a browser's does.
    global.MessageChannel = class {
      constructor() {
        this.port1 = { onmessage: null };
        this.port2 = { postMessage: () => { posted += 1; realImmediate(() => this.port1.onmessage({ data: null })); } };
      }
    };
    global.setImmediate = undefined;
    const timeouts = jest.spyOn(global, 'setTimeout');
    try {
      let browserSearch;
      jest.isolateModules(() => { browserSearch = require('../../evolver/ga').runSearch; });
      const s = resolveSettings({ runs: 2, generations: 4, population: 10, seed: 1 });
      const result = await browserSearch(INT, s, { evaluate: closeness });
      expect(result.history).toHaveLength(10);
      expect(posted).toBe(10); // one yield per generation
      expect(timeouts).not.toHaveBeenCalled();
    } finally {
      timeouts.mockRestore();
      global.setImmediate = realImmediate;
      global.MessageChannel = RealChannel;
    }
  });

  test('a fitness function returning NaN is a clear error, not a NaN fitness', async () => {
    const s = resolveSettings({ runs: 1, generations: 1, population: 4 });
    await expect(runSearch(INT, s, { evaluate: async (jobs) => jobs.map(() => ({ fitness: NaN })) }))
      .rejects.toThrow(/returned NaN \(not a finite number\)/);
  });

  test('top-N keeps distinct behaviours, best first', async () => {
    // Behaviour key = the number's last digit: at most 10 distinct behaviours exist.
    const evaluate = async (jobs) => jobs.map((j) => ({ fitness: j.phenotype.length, key: j.phenotype.slice(-1) }));
    const s = resolveSettings({ runs: 1, generations: 5, population: 30, top: 5, seed: 3 });
    const { top } = await runSearch(INT, s, { evaluate });
    expect(top).toHaveLength(5);
    expect(new Set(top.map((t) => t.phenotype.slice(-1))).size).toBe(5);
    for (let i = 1; i < top.length; i++) expect(top[i - 1].fitness).toBeGreaterThanOrEqual(top[i].fitness);
  });
});

describe('generation gap and settings', () => {
  test('offspring = ceil(G·n) rounded up to even, leaving room for elites', () => {
    expect(offspringCount(resolveSettings({ population: 100, generationGap: 0.9 }))).toBe(90);
    expect(offspringCount(resolveSettings({ population: 100, generationGap: 0.87 }))).toBe(88);
    expect(offspringCount(resolveSettings({ population: 7, generationGap: 1 }))).toBe(7);
    expect(offspringCount(resolveSettings({ population: 100, generationGap: 1, elitism: 3 }))).toBe(97);
  });

  test.each([
    [{ population: 0 }, /population: must be a whole number in \[2, 1000000\], got 0/],
    [{ generationGap: 1.5 }, /generationGap: must be a number in \(0, 1\], got 1.5/],
    [{ generationGap: 0 }, /generationGap: must be a number in \(0, 1\]/],
    [{ minCodon: -3 }, /minCodon: must be a whole number in \[0, /],
    [{ mutation: 'lots' }, /mutation: must be a number in \[0, 1\], got "lots"/],
    [{ minCodon: 9, maxCodon: 9 }, /minCodon: must be below maxCodon \(9\)/],
    [{ selection: 'random' }, /selection: must be one of roulette, tournament/],
    [{ populaton: 5 }, /populaton: is not a setting/],
  ])('%j is refused naming the parameter and its range', (input, message) => {
    expect(() => resolveSettings(input)).toThrow(message);
  });

  test('codon size sets the default max codon', () => {
    expect(resolveSettings({ codonSize: 4 }).maxCodon).toBe(15);
    expect(resolveSettings({}).maxCodon).toBe(255);
  });
});
