'use strict';
// Plugs the robot panel into the IDE: the gallery's Connect button opens it over the blocks
// column (the arena stays in view, with each robot's ghost canvas laid over the arena canvas), the
// simulator outcome comes from the app's simulator worker, and the words follow the app's language.
// The panel has a part per linked robot (two NXTs at once, host links 1 and 2: app/host/robot-links.js),
// each complete under its own tab (NXT 1, NXT 2): connect, monitors, drive pad, Play, calibration, log. With a team in the arena each
// part plays its robot's tab's program from its start pose, and Play on robot with both linked starts
// both robots' programs at once, each compared with the simulator's run of the whole team.
const { print } = require('../../../lang');
const { createSimChannel } = require('../sim-channel');
const { robotMarkup } = require('./markup');
const { createRobotWords } = require('./words');
const { createGhostLayer } = require('./ghost-layer');
const { createRobotPanel } = require('./panel');
const { createCalibration } = require('./calibration');

const SECOND_LINK = 2;
const LINKS = [1, SECOND_LINK];

/** The host as one link's part of the panel sees it: its calls name the link, it hears only its link's events. */
function linkHost(host, link) {
  const mine = (data) => (link === 1 ? !(data && data.link === SECOND_LINK) : Boolean(data && data.link === link));
  return {
    call: link === 1 ? host.call : (method, params = {}) => host.call(method, { ...params, link }),
    // The host going away ('disconnected') concerns every link.
    on: (event, fn) => host.on(event, (data) => { if (event === 'disconnected' || mine(data)) fn(data); }),
  };
}

/**
 * @param {{host, i18n, button: HTMLElement, container: HTMLElement, arenaCanvas: HTMLCanvasElement,
 *   program: () => object|null, setting: () => {arena, profile, steps, seed},
 *   saveProfile: (overrides: object) => void, onPlayed?: (outcome: object, program: object) => void,
 *   teamRobots: () => ({name, start, program}[]|{problem: string}|null)}} deps  saveProfile: the project's
 *   new robot profile overrides; onPlayed: each finished Play on robot of the first robot (the lesson
 *   checks read it); teamRobots: the arena's robots and their programs (robots/mount.js runRobots),
 *   {problem} when they cannot run, or null with one robot (the first link plays the workspace's program)
 * @returns {{panel, relabel(), showProfile()}} showProfile after another project opened or the level changed
 */
function mountRobotPanel({ host, i18n, button, container, arenaCanvas, program, setting, saveProfile, onPlayed, teamRobots }) {
  const doc = container.ownerDocument;
  const words = createRobotWords(i18n);
  const root = doc.createElement('section');
  root.id = 'robot-panel';
  root.className = 'robot-panel';
  root.setAttribute('role', 'region');
  root.hidden = true;
  // Fixed markup; every user-visible value is set as text later. A tab per linked robot shows its
  // part (one at a time, so every control on show keeps a name of its own).
  root.innerHTML = `<div class="rb-links"><div role="tablist" data-rb-i18n-aria="rbLinkTabs">${LINKS.map((link) =>
    `<button type="button" role="tab" id="rb-link-${link}" aria-controls="rb-part-${link}"></button>`).join('')}</div>` +
    '<button type="button" id="rb-close" class="rb-close" data-rb-i18n="rbClose"></button></div>' +
    LINKS.map((link) => `<div class="rb-robot" id="rb-part-${link}" role="tabpanel" aria-labelledby="rb-link-${link}">${robotMarkup(link === 1 ? 'rb' : `rb${link}`)}</div>`).join('');
  container.append(root);
  const tabs = LINKS.map((link) => root.querySelector(`#rb-link-${link}`));
  function showLink(link) {
    tabs.forEach((tab, i) => {
      const on = i + 1 === link;
      tab.setAttribute('aria-selected', String(on));
      tab.tabIndex = on ? 0 : -1;
      root.querySelector(`#rb-part-${i + 1}`).hidden = !on;
    });
  }
  tabs.forEach((tab, i) => {
    tab.addEventListener('click', () => showLink(i + 1));
    tab.addEventListener('keydown', (event) => {
      const step = { ArrowRight: 1, ArrowLeft: -1 }[event.key];
      if (!step) return;
      event.preventDefault();
      const next = (i + step + tabs.length) % tabs.length;
      showLink(next + 1);
      tabs[next].focus();
    });
  });
  showLink(1);

  const canUseWorkers = typeof Worker === 'function' && location.protocol !== 'file:';
  const sim = createSimChannel({ createWorker: () => (canUseWorkers ? new Worker('dist/sim-worker.js') : null) });
  const team = () => {
    const list = teamRobots();
    return Array.isArray(list) ? list : null;
  };
  /** Robot `index` of the team ({name, start, program}), or {problem}; null: no team, the first robot is the workspace's. */
  function ownRobot(index) {
    const list = teamRobots();
    if (list === null) return index === 0 ? null : { problem: words.t('rbNeedTwoRobots') };
    return Array.isArray(list) ? list[index] : list;
  }
  let together = false; // Play on robot started every linked robot at once
  const robots = [];

  // Both robots linked play together: the simulator runs the whole team; a robot alone, itself from its start.
  function simulateFor(index) {
    return () => {
      const list = team();
      if (!list) return null;
      const { arena, profile, seed, steps } = setting();
      const players = together ? list.slice(0, robots.length) : [list[index]];
      const runList = players.map((r) => ({ name: r.name, colour: r.colour, start: r.start, program: r.program }));
      return sim.run({ robots: runList, arena, profile, seed, steps }).then((episode) => episode.team[players.indexOf(list[index])]);
    };
  }

  async function playAll() {
    const ready = robots.filter((r) => r.panel.state.connected && !r.panel.state.playing);
    together = ready.length > 1;
    try {
      await Promise.all(ready.map((r) => r.panel.play()));
    } finally {
      together = false;
    }
  }

  function mountRobot(part, index) {
    const link = index + 1;
    const prefix = link === 1 ? 'rb' : `rb${link}`;
    const overlay = doc.createElement('canvas');
    overlay.className = 'rb-ghost';
    overlay.setAttribute('aria-hidden', 'true');
    // After the ghosts of the robots before, so the first robot's stays the first over the arena.
    const ghosts = arenaCanvas.parentElement.querySelectorAll('.rb-ghost');
    (ghosts.length ? ghosts[ghosts.length - 1] : arenaCanvas).insertAdjacentElement('afterend', overlay);
    const ghost = createGhostLayer({ overlay, arenaCanvas, pixelRatio: doc.defaultView.devicePixelRatio || 1, link });
    const own = linkHost(host, link);
    const robot = { connected: false };
    robot.calibration = createCalibration({
      root: part, host: own, t: words.t, prefix, connected: () => robot.connected,
      level: () => setting().level, // beginners see colours by name, no numbers (showProfile after a level change)
      overrides: () => setting().profile || {},
      saveOverrides: (overrides) => {
        saveProfile(overrides);
        robots.forEach((r) => r.calibration.showProfile()); // one profile for the project's robots
      },
    });
    robot.panel = createRobotPanel({
      root: part, host: own, t: words.t, language: words.language, ghost, print, setting, prefix, link, sim, playAll,
      onPlayed: link === 1 ? onPlayed : undefined,
      // With a team, this robot's tab's program from its start pose; the first robot alone plays the workspace's.
      program: () => {
        const r = ownRobot(index);
        return r === null ? program() : r.problem ? r : r.program;
      },
      start: () => {
        const r = ownRobot(index);
        return r === null ? undefined : r.problem ? r : r.start;
      },
      simulate: simulateFor(index),
      onButtons: (s) => {
        robot.connected = s.connected;
        robot.calibration.refresh(s.busy);
      },
    });
    return robot;
  }
  LINKS.forEach((link, index) => robots.push(mountRobot(root.querySelector(`#rb-part-${link}`), index)));
  const panel = robots[0].panel;

  // Over the blocks column, so the arena (and the ghost in it) stays in view.
  const blocksColumn = doc.getElementById('blocks-region');
  const place = () => {
    if (!blocksColumn) return;
    Object.assign(root.style, {
      left: `${blocksColumn.offsetLeft}px`, top: `${blocksColumn.offsetTop}px`,
      width: `${blocksColumn.offsetWidth}px`, height: `${blocksColumn.offsetHeight}px`,
    });
  };
  const open = () => {
    root.hidden = false;
    place();
    robots.forEach((r) => r.calibration.showProfile()); // another project may have opened since
    button.setAttribute('aria-expanded', 'true');
    robots.forEach((r) => r.panel.redrawGhost());
    showLink(1);
    root.querySelector('input[name="rb-how"]:checked').focus();
  };
  const close = () => {
    root.hidden = true;
    button.setAttribute('aria-expanded', 'false');
  };
  root.querySelector('#rb-close').addEventListener('click', close);
  // Esc leaves the panel, and the keyboard goes back to the button that opened it.
  root.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || event.defaultPrevented) return;
    event.preventDefault();
    close();
    button.focus();
  });
  button.disabled = false;
  button.removeAttribute('aria-disabled');
  button.removeAttribute('title');
  button.removeAttribute('data-i18n-title');
  button.setAttribute('aria-controls', root.id);
  button.setAttribute('aria-expanded', 'false');
  button.addEventListener('click', () => (root.hidden ? open() : close()));
  doc.defaultView.addEventListener('resize', () => {
    place();
    robots.forEach((r) => r.panel.redrawGhost());
  });

  const relabel = () => {
    words.apply(root);
    tabs.forEach((tab, i) => { tab.textContent = words.t('rbLinkTab', { n: i + 1 }); });
    root.setAttribute('aria-label', words.t('rbTitle'));
    robots.forEach((r) => { r.panel.relabel(); r.calibration.relabel(); });
  };
  relabel();
  // The monitors say colours by name only at the beginner level: they follow a level change too.
  return { panel, relabel, showProfile: () => robots.forEach((r) => { r.calibration.showProfile(); r.panel.relabel(); }) };
}

module.exports = { mountRobotPanel };
