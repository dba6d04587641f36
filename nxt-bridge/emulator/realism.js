'use strict';
// How real the emulated brick is. REALISTIC is the default of `evobot nxt emulate` and of the app's
// emulated brick; IDEAL (`--ideal`) is the zero-latency twin with ideal motors the fast tests use.
// Where each figure comes from: docs/nxt.md, "Realistic defaults".
const REALISTIC = Object.freeze({
  latencyMs: 30, // one way per telegram: ≈ 60–80 ms a round trip with the jitter (13 transactions/s)
  jitterMs: 10,
  turnaroundMs: 30, // the brick's Bluetooth module switching from sending back to receiving
  idealMotors: false, // coast ramp, inertia and run-on (motor-model.js)
  ultrasonicEchoMs: 25, // a single-shot ping's echo is in its registers this long after the command
});
const IDEAL = Object.freeze({ latencyMs: 0, jitterMs: 0, turnaroundMs: 0, idealMotors: true, ultrasonicEchoMs: 0 });

/** Host and firmware options of a realism level, with explicit overrides (undefined = keep). */
function realismOptions(ideal, overrides = {}) {
  const base = ideal ? IDEAL : REALISTIC;
  const pick = (k) => (overrides[k] === undefined ? base[k] : overrides[k]);
  return {
    host: { latencyMs: pick('latencyMs'), jitterMs: pick('jitterMs'), turnaroundMs: pick('turnaroundMs') },
    firmware: { idealMotors: pick('idealMotors'), ultrasonicEchoMs: pick('ultrasonicEchoMs') },
  };
}

module.exports = { REALISTIC, IDEAL, realismOptions };
