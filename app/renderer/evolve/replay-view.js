'use strict';
// The panel's own arena picture: replays an episode the evolution worker computed (the best so
// far, or a gallery card) with the app's player and arena view, so it looks like a normal run.
const { createPlayer } = require('../player');
const { createArenaView } = require('../arena-view');
const { getArena } = require('../../../sim/arenas');
const { makeProfile } = require('../../../sim/profile');

const REPLAY_SPEED = 5; // 'faster': a 300-step episode plays in a few seconds

/** @param {{canvas, stage, devicePixelRatio?, raf?, onFinished?: () => void}} options  onFinished: a replay has played to its end */
function createReplayView({ canvas, stage, devicePixelRatio = 1, raf = requestAnimationFrame, onFinished = () => {} }) {
  const view = createArenaView({ canvas, stage, devicePixelRatio, maxHeight: () => 260 });
  const profile = makeProfile({});
  const show = { trail: true, heatmap: true, sensors: false, legend: false };
  let arena = null;
  let scheduled = false;
  let told = 0; // the player's endings already reported to onFinished
  const player = createPlayer({ onChange: () => schedule() });
  player.setSpeed(REPLAY_SPEED);

  function schedule() {
    if (scheduled) return;
    scheduled = true;
    raf(loop);
  }
  function loop() {
    scheduled = false;
    player.tick();
    // A team's run (robots/race.js teamEpisode) draws every robot, over the whole team's heatmap.
    const team = player.episode && player.episode.team ? { robots: [], heatmapOf: 'all' } : null;
    if (arena) view.show({ arena, profile, show, replay: player, team });
    if (player.state === 'playing') schedule();
    else if (player.state === 'finished' && player.endings !== told) {
      told = player.endings;
      onFinished();
    }
  }

  return {
    player,
    /** @param {{frames, result}} episode (a team's too) @param {string} arenaName */
    play(episode, arenaName) {
      arena = getArena(arenaName);
      player.load(episode);
      player.play();
    },
    /** The arena with no robot path yet (before the first behaviour arrives). */
    showArena(arenaName) {
      arena = getArena(arenaName);
      player.clear();
    },
    /** Sizes the picture to its stage again (the panel was hidden when it was first drawn). */
    refit() {
      if (arena) view.refit();
    },
  };
}

module.exports = { createReplayView };
