'use strict';
// The evolution worker's work, free of the worker itself so Node tests run it directly:
//   in:  {type:'start', job: {kind:'evolve'|'explore', settings, replay}}   {type:'stop'}
//   out: {type:'progress', event}  {type:'best', phenotype, fitness, episode}  (live replay)
//        {type:'done', result, gallery: {top, bottom}}  {type:'error', message, field?}
// Gallery entries are replayed with the same runEpisode (arena, steps, seed) the fitness used,
// so the score on a card is what running the program in the arena shows; a team (replay.team > 1)
// is replayed as the fitness ran it, its copies on the same start poses (runRobots, teamStarts).
const lang = require('../../../lang');
const { runEpisode } = require('../../../sim/episode');
const { getArena } = require('../../../sim/arenas');
const { makeProfile } = require('../../../sim/profile');
const { runRobots } = require('../../../sim/arena-robots');
const { evolve, explore, createPool } = require('../../../evolver');
const { yieldToEventLoop } = require('../../../evolver/ga'); // lets the worker read its `stop` message between generations (evaluation is synchronous)
const { teamStarts } = require('../../../evolver/fitness');
const { teamEpisode } = require('../robots/race');
const { replayRuns } = require('./settings');

const SCORE = { maze: (r) => r.fitness.maze, codelength: (r) => r.fitness.codelength, food: (r) => r.foodEaten };

/** One episode of a program in an arena, as the fitness ran it (`trace` adds the frames). */
function replayEpisode(phenotype, arenaName, replay, trace = false) {
  const program = lang.parse(phenotype, { source: 'behaviour' });
  return runEpisode({ program, arena: getArena(arenaName), profile: makeProfile({}), steps: replay.steps, seed: replay.seed, trace });
}

/** A team's run of a program's copies in an arena, as the fitness ran it: {robots, visits}. */
function replayTeam(phenotype, arenaName, replay, trace = false) {
  const program = lang.parse(phenotype, { source: 'behaviour' });
  const arena = getArena(arenaName);
  const robots = teamStarts(arena, replay.team, replay.seed).map((start) => ({ program, start }));
  return runRobots({ arena, profile: makeProfile({}), robots, steps: replay.steps, seed: replay.seed, trace });
}

const isTeam = (replay) => (replay.team || 1) > 1;

/**
 * A card's episode in one arena and its score. A team's card shows the first robot's trail over
 * the whole team's heatmap; its score is the team's (the mean of its robots').
 */
function galleryEpisode(phenotype, name, replay) {
  if (!isTeam(replay)) {
    const { path, visits, goalReached, steps, foodEaten, fitness } = replayEpisode(phenotype, name, replay);
    const episode = { arena: name, path, visits: { ...visits, counts: Array.from(visits.counts) }, goalReached, steps, foodEaten, fitness };
    return { episode, score: SCORE[replay.fitness](episode) };
  }
  const run = replayTeam(phenotype, name, replay);
  const { path, goalReached, steps, foodEaten, fitness } = run.robots[0];
  const score = run.robots.reduce((sum, r) => sum + SCORE[replay.fitness](r), 0) / run.robots.length;
  return { episode: { arena: name, path, visits: run.visits, goalReached, steps, foodEaten, fitness }, score };
}

/** Replayed gallery cards: each behaviour's episode in every arena from each start pose (from its own when Explore drew one), the score their mean. */
function galleryEntries(entries, replay, foundAt) {
  return entries.map((entry, rank) => {
    const played = replayRuns(replay, entry.start).map(({ arena, seed }) => galleryEpisode(entry.phenotype, arena, { ...replay, seed }));
    const episodes = played.map((p) => p.episode);
    const score = played.reduce((sum, p) => sum + p.score, 0) / played.length;
    const card = { rank, phenotype: entry.phenotype, fitness: entry.fitness, score, found: foundAt.get(entry.phenotype) || null, episodes };
    return entry.start === undefined ? card : { ...card, start: entry.start }; // Explore drew its start pose
  });
}


/**
 * Runs one job, posting progress; resolves when it is done or stopped.
 * @param {{kind, settings, replay}} job
 * @param {{post: function(Object), signal: {aborted: boolean}, spawn?: function}} io
 *   spawn: makes an evaluation worker channel (when settings.workers > 0)
 */
async function runJob(job, { post, signal, spawn, live = createLiveBest() }) {
  const foundAt = new Map(); // phenotype → {run, generation} it was first evaluated in
  let at = { run: 0, generation: 0 };
  let bestShown = null;
  const scores = []; // every evaluated score, for the explore panel's histogram
  const makePool = async (options) => {
    const pool = await createPool({ ...options, spawn });
    return {
      ...pool,
      async evaluate(jobs) {
        await yieldToEventLoop();
        for (const { phenotype } of jobs) if (!foundAt.has(phenotype)) foundAt.set(phenotype, { ...at });
        const results = await pool.evaluate(jobs);
        for (const r of results) if (!r.invalid) scores.push(r.fitness);
        return results;
      },
    };
  };
  const postBest = ({ phenotype, fitness }) => {
    if (isTeam(job.replay)) {
      post({ type: 'best', phenotype, fitness, episode: teamEpisode(replayTeam(phenotype, job.replay.arenas[0], job.replay, true)) });
      return;
    }
    const { frames, ...result } = replayEpisode(phenotype, job.replay.arenas[0], job.replay, true);
    post({ type: 'best', phenotype, fitness, episode: { frames, result } });
  };
  live.begin(postBest);
  const showBest = (phenotype, fitness) => {
    if (!phenotype || phenotype === bestShown) return;
    bestShown = phenotype;
    live.offer({ phenotype, fitness });
  };
  const onProgress = (event) => {
    if (event.type === 'generation') at = { run: event.run, generation: event.generation + 1 };
    if (event.type === 'run') at = { run: event.run + 1, generation: 0 };
    post({ type: 'progress', event });
    if (event.bestPhenotype) showBest(event.bestPhenotype, event.best);
  };
  const search = job.kind === 'explore' ? explore : evolve;
  const result = await search(job.settings, { onProgress, signal, makePool }).finally(() => live.end());
  const gallery = { top: galleryEntries(result.top, job.replay, foundAt), bottom: galleryEntries(result.bottom, job.replay, foundAt) };
  const summary = { ...result, top: undefined, bottom: undefined, scores: job.kind === 'explore' ? scores : undefined };
  post({ type: 'done', result: JSON.parse(JSON.stringify(summary)), gallery });
}

/**
 * The live replay of the best so far. Each one is a traced episode the page replays in about a
 * quarter of a second, while a quick job finds a new best every few milliseconds: the next is
 * replayed (and sent) only once the page says it has shown the last ({type:'shown'}), the newest
 * waiting best then, so the page sees whole replays and the search is not slowed by replays
 * nobody sees (they had cost a small job's search 40 %).
 */
function createLiveBest() {
  let send = null;
  let showing = false;
  let waiting = null;
  return {
    begin(sendBest) {
      send = sendBest;
      showing = false;
      waiting = null;
    },
    offer(best) {
      if (!send) return;
      if (showing) {
        waiting = best;
        return;
      }
      showing = true;
      send(best);
    },
    shown() {
      showing = false;
      const next = waiting;
      waiting = null;
      if (next) this.offer(next);
    },
    end() {
      send = null;
      waiting = null;
    },
  };
}

/**
 * The worker's message handler: one job at a time; `stop` aborts it after the current
 * generation and the job still posts what it found; `shown` asks for the next best's replay.
 */
function createEvolveService({ post, spawn }) {
  let signal = null;
  const live = createLiveBest();
  return async function handle(message) {
    if (message.type === 'stop') {
      if (signal) signal.aborted = true;
      return;
    }
    if (message.type === 'shown') {
      live.shown();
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
      await runJob(message.job, { post, signal, spawn, live });
    } catch (err) {
      const text = err && err.userFacing ? err.message : `The evolution stopped with an internal error: ${err && err.message}`;
      post({ type: 'error', message: text, field: err && err.parameter });
    } finally {
      signal = null;
    }
  };
}

module.exports = { createEvolveService, runJob, replayEpisode, replayTeam, galleryEntries, SCORE };
