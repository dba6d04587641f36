'use strict';
// Plugs the robot panel into the IDE: the gallery's Connect button opens it over the blocks
// column (the arena stays in view, with the ghost canvas laid over the arena canvas), the
// simulator outcome comes from the app's simulator worker, and the words follow the app's language.
const { print } = require('../../../lang');
const { createSimChannel } = require('../sim-channel');
const { PANEL_HTML } = require('./markup');
const { createRobotWords } = require('./words');
const { createGhostLayer } = require('./ghost-layer');
const { createRobotPanel } = require('./panel');
const { createCalibration } = require('./calibration');
const { createSecondLink } = require('./second-link');

/**
 * @param {{host, i18n, button: HTMLElement, container: HTMLElement, arenaCanvas: HTMLCanvasElement,
 *   program: () => object|null, setting: () => {arena, profile, steps, seed},
 *   saveProfile: (overrides: object) => void, onPlayed?: (outcome: object, program: object) => void,
 *   teamRobots: () => ({name, start, program}[]|{problem: string})}} deps  saveProfile: the project's
 *   new robot profile overrides; onPlayed: each finished Play on robot (the lesson checks read it);
 *   teamRobots: the arena's robots and their programs, for the second NXT (second-link.js)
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
  root.innerHTML = PANEL_HTML; // fixed markup; every user-visible value is set as text later
  container.append(root);

  const overlay = doc.createElement('canvas');
  overlay.className = 'rb-ghost';
  overlay.setAttribute('aria-hidden', 'true');
  arenaCanvas.insertAdjacentElement('afterend', overlay);
  const ghost = createGhostLayer({ overlay, arenaCanvas, pixelRatio: doc.defaultView.devicePixelRatio || 1 });

  const canUseWorkers = typeof Worker === 'function' && location.protocol !== 'file:';
  let connected = false;
  const calibration = createCalibration({
    root, host, t: words.t, connected: () => connected, level: () => setting().level,
    overrides: () => setting().profile || {},
    saveOverrides: (overrides) => {
      saveProfile(overrides);
      calibration.showProfile();
    },
  });
  // The panel's robot is link 1: events of the second link (tagged link 2) are the second section's.
  const firstHost = { call: host.call, on: (event, fn) => host.on(event, (data) => { if (!(data && data.link === 2)) fn(data); }) };
  let second = null;
  const panel = createRobotPanel({
    root, host: firstHost, t: words.t, ghost, program, print, setting, onPlayed,
    onButtons: (s) => {
      connected = s.connected;
      calibration.refresh(s.busy);
      if (second) second.refresh();
    },
    sim: createSimChannel({ createWorker: () => (canUseWorkers ? new Worker('dist/sim-worker.js') : null) }),
  });

  second = createSecondLink({ root, host, t: words.t, arenaCanvas, firstConnected: () => connected, robots: teamRobots, print, setting });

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
    calibration.showProfile(); // another project may have opened since
    button.setAttribute('aria-expanded', 'true');
    panel.redrawGhost();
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
    panel.redrawGhost();
  });

  const relabel = () => {
    words.apply(root);
    root.setAttribute('aria-label', words.t('rbTitle'));
    panel.relabel();
    second.relabel();
  };
  relabel();
  return { panel, relabel, showProfile: () => calibration.showProfile() };
}

module.exports = { mountRobotPanel };
