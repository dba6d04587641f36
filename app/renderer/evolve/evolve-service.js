'use strict';
// The evolution worker's work, free of the worker itself so Node tests run it directly:
//   in:  {type:'start', job: {kind:'evolve'|'explore', settings, replay}}   {type:'stop'}
//   out: {type:'progress', event}  {type:'best', phenotype, fitness, episode}  (live replay)
//        {type:'done', result, gallery: {top, bottom}}  {type:'error', message, field?}
// Gallery entries are replayed with the same runEpisode (arena, steps, seed) the fitness used,
// so the score on a card is what running the program in the arena shows.
const lang = require('../../../lang');
const { runEpisode } = require('../../../sim/episode');
const { getArena } = require('../../../sim/arenas');
const { makeProfile } = require('../../../sim/profile');
const { evolve, explore, createPool } = require('../../../evolver');

const SCORE = { maze: (r) => r.fitness.maze, codelength: (r) => r.fitness.codelength, food: (r) => r.foodEaten };

/** One episode of a program in an arena, as the fitness ran it (`trace` adds the frames). */
function replayEpisode(phenotype, arenaName, replay, trace = false) {
  const program = lang.parse(phenotype, { source: 'behaviour' });
  return runEpisode({ program, arena: getArena(arenaName), profile: makeProfile({}), steps: replay.steps, seed: replay.seed, trace });
}

/** Replayed gallery cards: each behaviour's episode in every arena, the score their mean. */
function galleryEntries(entries, replay, foundAt) {
  return entries.map((entry, rank) => {
    const episodes = replay.arenas.map((name) => {
      const { path, visits, goalReached, steps, foodEaten, fitness } = replayEpisode(entry.phenotype, name, replay);
      return { arena: name, path, visits: { ...visits, counts: Array.from(visits.counts) }, goalReached, steps, foodEaten, fitness };
    });
    const score = episodes.reduce((sum, e) => sum + SCORE[replay.fitness](e), 0) / episodes.length;
    return { rank, phenotype: entry.phenotype, fitness: entry.fitness, score, found: foundAt.get(entry.phenotype) || null, episodes };
  });
}

/** Lets the worker read its `stop` message between generations (evaluation is synchronous). */
const yieldToMessages = () => new Promise((resolve) => setTimeout(resolve, 0));

/**
 * Runs one job, posting progress; resolves when it is done or stopped.
 * @param {{kind, settings, replay}} job
 * @param {{post: function(Object), signal: {aborted: boolean}, spawn?: function}} io
 *   spawn: makes an evaluation worker channel (when settings.workers > 0)
 */
async function runJob(job, { post, signal, spawn }) {
  const foundAt = new Map(); // phenotype → {run, generation} it was first evaluated in
  let at = { run: 0, generation: 0 };
  let bestShown = null;
  const scores = []; // every evaluated score, for the explore panel's histogram
  const makePool = async (options) => {
    const pool = await createPool({ ...options, spawn });
    return {
      ...pool,
      async evaluate(jobs) {
        await yieldToMessages();
        for (const { phenotype } of jobs) if (!foundAt.has(phenotype)) foundAt.set(phenotype, { ...at });
        const results = await pool.evaluate(jobs);
        for (const r of results) if (!r.invalid) scores.push(r.fitness);
        return results;
      },
    };
  };
  const showBest = (phenotype, fitness) => {
    if (!phenotype || phenotype === bestShown) return;
    bestShown = phenotype;
    const { frames, ...result } = replayEpisode(phenotype, job.replay.arenas[0], job.replay, true);
    post({ type: 'best', phenotype, fitness, episode: { frames, result } });
  };
  const onProgress = (event) => {
    if (event.type === 'generation') at = { run: event.run, generation: event.generation + 1 };
    if (event.type === 'run') at = { run: event.run + 1, generation: 0 };
    post({ type: 'progress', event });
    if (event.bestPhenotype) showBest(event.bestPhenotype, event.best);
  };
  const search = job.kind === 'explore' ? explore : evolve;
  const result = await search(job.settings, { onProgress, signal, makePool });
  const gallery = { top: galleryEntries(result.top, job.replay, foundAt), bottom: galleryEntries(result.bottom, job.replay, foundAt) };
  const summary = { ...result, top: undefined, bottom: undefined, scores: job.kind === 'explore' ? scores : undefined };
  post({ type: 'done', result: JSON.parse(JSON.stringify(summary)), gallery });
}

/**
 * The worker's message handler: one job at a time; `stop` aborts it after the current
 * generation and the job still posts what it found.
 */
function createEvolveService({ post, spawn }) {
  let signal = null;
  return async function handle(message) {
    if (message.type === 'stop') {
      if (signal) signal.aborted = true;
      return;
    }
    if (message.type !== 'start') {
      post({ type: 'error', message: `evolution worker: unknown message type '${message.type}'` });
      return;
    }
    if (signal) {
      post({ type: 'error', message: 'an evolution is already running' });
      return;
    }
    signal = { aborted: false };
    try {
      await runJob(message.job, { post, signal, spawn });
    } catch (err) {
      const text = err && err.userFacing ? err.message : `The evolution stopped with an internal error: ${err && err.message}`;
      post({ type: 'error', message: text, field: err && err.parameter });
    } finally {
      signal = null;
    }
  };
}

module.exports = { createEvolveService, runJob, replayEpisode, galleryEntries, SCORE };
