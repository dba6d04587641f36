'use strict';
// Replays a precomputed episode. The simulation never sees the clock: the animation loop
// calls tick() once per display frame, and the speed only chooses how many of the episode's
// frames each tick shows. Pure logic (no DOM), so it is tested without a browser.

// Frames shown per tick, from slow motion (one frame every 30 ticks) to everything at once.
const SPEEDS = Object.freeze([
  { id: 'slowest', framesPerTick: 1 / 30 },
  { id: 'slow', framesPerTick: 1 / 10 },
  { id: 'gentle', framesPerTick: 1 / 4 },
  { id: 'normal', framesPerTick: 1 },
  { id: 'fast', framesPerTick: 4 },
  { id: 'faster', framesPerTick: 20 },
  { id: 'instant', framesPerTick: Infinity },
]);

/**
 * State: 'empty' (nothing loaded), 'ready' (at the start pose), 'playing', 'paused',
 * 'stopped' (halted where it was; the next play starts over) and 'finished'.
 * index is the last frame shown, -1 for the start pose.
 * @param {{onChange?: (player) => void}} options
 */
function createPlayer({ onChange = () => {} } = {}) {
  let episode = null;
  let index = -1;
  let state = 'empty';
  let speed = 3;
  let credit = 0; // fractional frames owed at slow speeds
  let endings = 0; // how many times a replay reached its end (each Run that finishes is one)

  const lastIndex = () => (episode ? episode.frames.length - 1 : -1);
  const changed = () => onChange(api);

  function moveTo(next) {
    index = Math.min(next, lastIndex());
    if (index >= lastIndex() && state !== 'finished') {
      state = 'finished';
      endings += 1;
    }
    changed();
  }

  const api = {
    get state() { return state; },
    get index() { return index; },
    get episode() { return episode; },
    get speed() { return speed; },
    get frame() { return episode && index >= 0 ? episode.frames[index] : null; },
    get finished() { return state === 'finished'; },
    /** Counts the replays that reached the end: a new count is a Run (or stepping) that finished. */
    get endings() { return endings; },

    /** @param {{frames: object[], result: object}} next */
    load(next) {
      episode = next;
      index = -1;
      credit = 0;
      state = 'ready';
      changed();
    },
    clear() {
      episode = null;
      index = -1;
      state = 'empty';
      changed();
    },
    play() {
      if (!episode) return;
      if (state === 'finished' || state === 'stopped') index = -1;
      state = 'playing';
      credit = 0;
      changed();
    },
    pause() {
      if (state !== 'playing') return;
      state = 'paused';
      changed();
    },
    stop() {
      if (state !== 'playing' && state !== 'paused') return;
      state = 'stopped';
      changed();
    },
    /** One action forward, then paused there. */
    step() {
      if (!episode || state === 'finished') return;
      if (state === 'stopped') index = -1;
      state = 'paused';
      moveTo(index + 1);
    },
    reset() {
      if (!episode) return;
      index = -1;
      state = 'ready';
      changed();
    },
    setSpeed(level) {
      speed = Math.max(0, Math.min(SPEEDS.length - 1, Math.round(level)));
      changed();
    },
    /** Called once per display frame by the animation loop. */
    tick() {
      if (state !== 'playing') return;
      const rate = SPEEDS[speed].framesPerTick;
      if (rate === Infinity) {
        moveTo(lastIndex());
        return;
      }
      credit += rate;
      const whole = Math.floor(credit + 1e-9);
      if (whole === 0) return;
      credit -= whole;
      moveTo(index + whole);
    },
  };
  return api;
}

module.exports = { createPlayer, SPEEDS };
