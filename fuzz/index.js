'use strict';
// The fuzz targets (fuzz/targets/*.js) and the loop that feeds one of them. A target exports
// { name, about, generate(random) → input, run(input) → 'accepted' | 'rejected' }: run throws
// only on a crash (anything but the clear rejection its reader is meant to give). Input i of a
// seed is made from its own random source, so any input can be made again from (seed, i).
const fs = require('fs');
const path = require('path');
const { createRandom } = require('./mutate');
const { deriveSeed } = require('../evolver/random');

const TARGETS_DIR = path.join(__dirname, 'targets');

function loadTargets() {
  return fs.readdirSync(TARGETS_DIR).filter((f) => f.endsWith('.js')).sort().map((f) => require(path.join(TARGETS_DIR, f)));
}

/** The input number `index` of a run with `seed`. */
function inputOf(target, seed, index) {
  return target.generate(createRandom(deriveSeed(seed, index)));
}

const SLOW_MS = 1000; // one input taking longer than this is reported as slow

/**
 * Feeds inputs [from, to) of a seed to a target.
 * @param {{onStart?: function(number), onCrash?: function(object), now?: function(): number}} hooks
 * @returns {{inputs, accepted, rejected, crashes: {index, message}[], slow: {index, ms}[]}}
 */
function fuzzTarget(target, { seed, from = 0, to, onStart = () => {}, onCrash = () => {}, now = () => performance.now() }) {
  const result = { inputs: 0, accepted: 0, rejected: 0, crashes: [], slow: [] };
  for (let index = from; index < to; index++) {
    onStart(index);
    const input = inputOf(target, seed, index);
    const started = now();
    try {
      result[target.run(input) === 'accepted' ? 'accepted' : 'rejected'] += 1;
    } catch (err) {
      const crash = { index, message: `${err && err.name}: ${err && err.message}`.slice(0, 300), stack: String(err && err.stack).split('\n').slice(1, 4).join(' | ') };
      result.crashes.push(crash);
      onCrash(crash);
    }
    const ms = now() - started;
    if (ms > SLOW_MS) result.slow.push({ index, ms: Math.round(ms) });
    result.inputs += 1;
  }
  return result;
}

module.exports = { loadTargets, fuzzTarget, inputOf, SLOW_MS };
