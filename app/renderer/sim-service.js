'use strict';
// The simulator side of the editor ⇄ simulator messages (MakeCode's pattern):
//   {type:'run', id, program, arena, profile, seed, steps}  →  {type:'done', id, frames, result}
//                                                            or {type:'error', id, message}
// It runs the same headless episode `evobot run` runs, with a trace, so what the app
// animates is that computation replayed. Pure: it runs in a Web Worker or on the main thread.
const { runEpisode } = require('../../sim/episode');
const { makeProfile } = require('../../sim/profile');

function handleSimMessage(message) {
  const id = message && message.id;
  if (!message || message.type !== 'run') {
    return { type: 'error', id, message: `simulator: unknown message type '${message && message.type}'` };
  }
  try {
    const { frames, ...result } = runEpisode({
      program: message.program,
      arena: message.arena,
      profile: makeProfile(message.profile || {}),
      steps: message.steps,
      seed: message.seed,
      trace: true,
    });
    return { type: 'done', id, frames, result };
  } catch (err) {
    const text = err && err.userFacing ? err.message : `The simulator stopped with an internal error: ${err && err.message}`;
    return { type: 'error', id, message: text };
  }
}

module.exports = { handleSimMessage };
