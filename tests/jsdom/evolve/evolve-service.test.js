'use strict';
// The evolution worker's work, run here without a worker: typed progress messages, a live best
// replay, stop keeping what was found, and gallery scores equal to a fresh run of the program.
const fs = require('fs');
const path = require('path');
const lang = require('../../../lang');
const { runEpisode } = require('../../../sim/episode');
const { getArena } = require('../../../sim/arenas');
const { makeProfile } = require('../../../sim/profile');
const { createEvolveService } = require('../../../app/renderer/evolve/evolve-service');
const { buildJob, defaultSettings } = require('../../../app/renderer/evolve/settings');

const grammar = (name) => fs.readFileSync(path.join(__dirname, '../../../grammars', `${name}.bnf`), 'utf8');

function colourJob(values = {}) {
  return buildJob({
    goal: 'interesting', arenas: ['colour'], grammarText: grammar('colours-example2'),
    values: { ...defaultSettings('interesting', 0), generations: 4, population: 10, steps: 120, ...values },
  });
}

/** Runs one job through the service; `onMessage` may answer (e.g. send stop). */
function run(job, onMessage = () => {}) {
  const messages = [];
  return new Promise((resolve) => {
    const handle = createEvolveService({
      post: (m) => {
        messages.push(m);
        onMessage(m, handle);
        if (m.type === 'done' || m.type === 'error') resolve(messages);
      },
    });
    handle({ type: 'start', job });
  });
}

test('posts a progress message per generation, the best so far as an episode, then the gallery', async () => {
  const messages = await run(colourJob());
  const progress = messages.filter((m) => m.type === 'progress' && m.event.type === 'generation');
  expect(progress.map((m) => m.event.generation)).toEqual([0, 1, 2, 3, 4]);
  const best = messages.filter((m) => m.type === 'best');
  expect(best.length).toBeGreaterThan(0);
  expect(best[0].episode.frames.length).toBe(best[0].episode.result.steps);
  const done = messages[messages.length - 1];
  expect(done.type).toBe('done');
  expect(done.result).toMatchObject({ cancelled: false, evaluations: expect.any(Number) });
  expect(done.result.history).toHaveLength(5);
  expect(done.gallery.top.length).toBeGreaterThan(1);
  expect(done.gallery.bottom.length).toBeGreaterThan(0);
  const scores = done.gallery.top.map((e) => e.score);
  expect(scores).toEqual([...scores].sort((a, b) => b - a));
});

test('the next best is replayed only once the page has shown the last one, and then the newest', async () => {
  const job = colourJob({ generations: 12, population: 16, seed: 5 });
  const unanswered = (await run(job)).filter((m) => m.type === 'best');
  expect(unanswered).toHaveLength(1); // the page never said it had shown it
  const answered = await run(job, (m, handle) => { if (m.type === 'best') handle({ type: 'shown' }); });
  const bests = answered.filter((m) => m.type === 'best');
  expect(bests.length).toBeGreaterThan(1);
  expect(bests[0].phenotype).toBe(unanswered[0].phenotype);
  // Each one is the newest best of the generations it waited for: fitness never goes down.
  bests.slice(1).forEach((b, i) => expect(b.fitness).toBeGreaterThanOrEqual(bests[i].fitness));
  // A late answer sends only the newest of the bests found meanwhile.
  let first = null;
  const late = await run(job, (m, handle) => {
    if (m.type === 'best' && !first) first = m;
    if (m.type === 'progress' && m.event.type === 'generation' && m.event.generation === 8) handle({ type: 'shown' });
  });
  const lateBests = late.filter((m) => m.type === 'best');
  expect(lateBests.length).toBeLessThanOrEqual(2);
  if (lateBests.length === 2) {
    const at8 = late.findIndex((m) => m.type === 'progress' && m.event.generation === 8);
    expect(late.indexOf(lateBests[1])).toBeGreaterThan(at8);
  }
});

test('a card\'s score is what running its program in the arena gives (same arena, steps, seed)', async () => {
  const messages = await run(colourJob({ seed: 4 }));
  const { gallery } = messages[messages.length - 1];
  for (const entry of [...gallery.top, ...gallery.bottom]) {
    const fresh = runEpisode({ program: lang.parse(entry.phenotype, { source: 'card' }), arena: getArena('colour'), profile: makeProfile({}), steps: 120, seed: 0 });
    expect(entry.score).toBe(fresh.fitness.codelength);
    expect(entry.score).toBeCloseTo(entry.fitness, 6);
    expect(entry.episodes[0].path).toEqual(fresh.path);
    expect(entry.found).toEqual({ run: 0, generation: expect.any(Number) });
  }
});

test('stop ends the search after the current generation and still delivers what was found', async () => {
  const job = colourJob({ generations: 200 });
  let stopped = false;
  const messages = await run(job, (m, handle) => {
    if (!stopped && m.type === 'progress' && m.event.generation === 1) {
      stopped = true;
      setTimeout(() => handle({ type: 'stop' }), 0);
    }
  });
  const done = messages[messages.length - 1];
  expect(done.type).toBe('done');
  expect(done.result.cancelled).toBe(true);
  expect(done.result.history.length).toBeLessThan(10);
  expect(done.gallery.top.length).toBeGreaterThan(0);
});

test('explore: random programs ranked by codelength, with every score for the histogram', async () => {
  const job = buildJob({
    mode: 'explore', goal: 'interesting', arenas: ['colour'], grammarText: grammar('colours-example2'), samples: 40,
    values: { ...defaultSettings('interesting', 0), steps: 100 },
  });
  const messages = await run(job);
  const done = messages[messages.length - 1];
  expect(done.type).toBe('done');
  expect(done.result.scores.length).toBe(done.result.evaluations);
  expect(Math.max(...done.result.scores)).toBeCloseTo(done.gallery.top[0].score, 6);
  expect(messages.some((m) => m.type === 'progress' && m.event.type === 'explore')).toBe(true);
});

test('a bad job is an error message, not a crash; a second start while running is refused', async () => {
  const bad = await run({ ...colourJob(), settings: { ...colourJob().settings, population: 1 } });
  expect(bad[bad.length - 1]).toMatchObject({ type: 'error', message: expect.stringMatching(/population/), field: 'population' });
  const replies = [];
  const handle = createEvolveService({ post: (m) => replies.push(m) });
  const first = handle({ type: 'start', job: colourJob() });
  await handle({ type: 'start', job: colourJob() });
  expect(replies.find((m) => m.type === 'error')).toMatchObject({ message: 'an evolution is already running' });
  await first;
});

test('"start from my program": the child\'s program is in the first generation, so the search starts at least that good', async () => {
  const mine = 'ifelse colour-ahead? 15 [ left 60 ] [ forward ]\nforward\nleft 10';
  const own = runEpisode({ program: lang.parse(mine, { source: 'mine' }), arena: getArena('colour'), profile: makeProfile({}), steps: 120, seed: 0 }).fitness.codelength;
  const job = buildJob({
    goal: 'interesting', arenas: ['colour'], grammarText: grammar('colours-example2'), startProgram: mine,
    values: { ...defaultSettings('interesting', 0), generations: 0, population: 6, steps: 120, seed: 9 },
  });
  const messages = await run(job);
  const done = messages[messages.length - 1];
  expect(done.result.history[0].best).toBeGreaterThanOrEqual(own);
  expect(done.gallery.top.some((e) => e.score === own)).toBe(true);
});
