'use strict';
const path = require('path');
const { evolve } = require('../../evolver/evolve');
const { createNodePool } = require('../../evolver/pool-node');
const { createPool } = require('../../evolver/pool');
const { loadGrammar } = require('../../evolver/files-node');

const MAZE = loadGrammar('maze');
const FIXTURE = path.join(__dirname, 'fixtures', 'moves-fitness.js');
const small = { runs: 2, generations: 3, population: 24, seed: 9 };
// Worker threads load the language, the simulator and matter-js each: allow for a busy machine.
jest.setTimeout(60000);

const comparable = (r) => ({ best: r.best, history: r.history, evaluations: r.evaluations, top: r.top });

describe('worker pool', () => {
  test('a search gives the same result on this thread and on 3 worker threads', async () => {
    const settings = { ...small, grammar: MAZE, fitness: { kind: 'maze', arenas: ['maze2'], steps: 200 } };
    const local = await evolve({ ...settings, workers: 0 }, { makePool: createNodePool });
    const three = await evolve({ ...settings, workers: 3 }, { makePool: createNodePool });
    expect(comparable(three)).toEqual(comparable(local));
    expect(local.top[0].visits.counts.length).toBe(local.top[0].visits.width * local.top[0].visits.height);
  });

  test('a custom fitness module is loaded in the workers and gets its options', async () => {
    const fitness = { kind: 'custom', module: FIXTURE, options: { turnCost: 0.5 }, arenas: ['maze1'], steps: 100 };
    const local = await evolve({ ...small, grammar: MAZE, fitness }, { makePool: createNodePool });
    const pooled = await evolve({ ...small, grammar: MAZE, fitness, workers: 2 }, { makePool: createNodePool });
    expect(comparable(pooled)).toEqual(comparable(local));
    // Scores are moves − 0.5·turns over 100 steps, so never above 100.
    expect(local.best.fitness).toBeLessThanOrEqual(100);
    expect(local.best.fitness).toBeGreaterThan(0);
  });

  test('an in-process score function works without workers', async () => {
    const fitness = { kind: 'custom', score: (r) => r.turns, arenas: ['maze1'], steps: 50 };
    const result = await evolve({ ...small, grammar: MAZE, fitness });
    expect(result.best.fitness).toBe(50); // some program turns on every step
  });

  test('several arenas score the mean', async () => {
    const arenas = ['maze1', 'maze2'];
    const pool = await createPool({ fitness: { kind: 'maze', arenas, steps: 150 } });
    const single = await Promise.all(arenas.map((a) => createPool({ fitness: { kind: 'maze', arenas: [a], steps: 150 } })));
    const job = [{ phenotype: 'ifelse (obstacle-ahead?) [ left ] [ forward ]' }];
    const [both] = await pool.evaluate(job);
    const each = await Promise.all(single.map(async (p) => (await p.evaluate(job))[0].fitness));
    expect(both.fitness).toBeCloseTo((each[0] + each[1]) / 2, 9);
  });

  test('a worker failure rejects with the message, and a phenotype the language refuses is invalid', async () => {
    await expect(createNodePool({ workers: 1, fitness: { kind: 'custom', module: '/nonexistent/fitness.js', arenas: ['maze1'] } }))
      .rejects.toThrow("fitness module '/nonexistent/fitness.js': cannot load it: no such file");
    const pool = await createNodePool({ workers: 1, fitness: { kind: 'maze', arenas: ['maze1'] } });
    try {
      const [r] = await pool.evaluate([{ phenotype: 'ifelse [ forward' }]);
      expect(r.invalid).toMatch(/line 1/);
    } finally {
      await pool.close();
    }
  });
});

describe('Web Worker glue', () => {
  // A stand-in for the browser's Worker: runs the worker protocol asynchronously on this thread.
  class FakeWorker {
    constructor(url) {
      this.url = url;
      this.listeners = { message: [], error: [] };
      this.handle = require('../../evolver/worker-core').createWorkerCore();
    }
    addEventListener(type, fn) { this.listeners[type].push(fn); }
    postMessage(msg) {
      const reply = this.handle(structuredClone(msg));
      setTimeout(() => this.listeners.message.forEach((fn) => fn({ data: structuredClone(reply) })), 0);
    }
    terminate() { this.terminated = true; }
  }

  test('createWebPool evaluates like the in-thread pool', async () => {
    const { createWebPool } = require('../../evolver/pool-web');
    const fitness = { kind: 'maze', arenas: ['maze1'], steps: 120 };
    const jobs = ['forward', 'ifelse (obstacle-ahead?) [ right ] [ forward ]', 'left forward', 'beep'].map((phenotype) => ({ phenotype }));
    const web = await createWebPool({ workers: 2, fitness, workerUrl: 'worker.js', WorkerClass: FakeWorker });
    const local = await createPool({ fitness });
    expect(await web.evaluate(jobs)).toEqual(await local.evaluate(jobs));
    await web.close();
  });
});
