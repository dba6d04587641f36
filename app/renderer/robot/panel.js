'use strict';
// The robot panel's behaviour: connect (port, brick name, or an emulated brick), monitors and
// the live graph from the host's robot.* events, manual driving (buttons and arrow keys), the
// log and the error list, and "Play on robot" with the ghost of the robot's odometry drawn over
// the arena next to the simulator's path, and both outcomes side by side.
const { compareOutcomes } = require('./outcome');
const { createSeries, drawSeries } = require('./graph');
const { DRIVE_BUTTONS } = require('./markup');
const { colourName } = require('../../../blocks/messages');

const EMULATED = Symbol('the brick emulated in the host');
const KEY_COMMANDS = { ArrowUp: 'forward', ArrowDown: 'backward', ArrowLeft: 'left', ArrowRight: 'right', ' ': 'stop' };
const MOVE_ACTIONS = new Set(['forward', 'backward', 'forward-until-bump']);
const TURN_ACTIONS = new Set(['left', 'right', 'turn-around']);

const wholeDegrees = (heading) => ((Math.round(heading) % 360) + 360) % 360;
const DRIVE_WORDS = Object.fromEntries(DRIVE_BUTTONS.map(([command, word]) => [command, word]));

/**
 * @param {object} deps
 * @param {HTMLElement} deps.root the panel's element, filled with markup.js's PANEL_HTML
 * @param {{call: Function, on: Function}} deps.host
 * @param {Function} deps.t the panel's words
 * @param {() => string} deps.language the UI language (colour names and numbers are said in it)
 * @param {{run: Function}} deps.sim the simulator channel (the outcome to compare with)
 * @param {{draw: Function, clear: Function}} deps.ghost
 * @param {() => object|null} deps.program the workspace's AST, or null while a block is unfinished
 * @param {(ast: object) => string} deps.print AST → program text
 * @param {() => {arena, profile, steps, seed}} deps.setting the project's arena, profile overrides and run settings
 * @param {(s: {busy: boolean, connected: boolean}) => void} [deps.onButtons] after the buttons were enabled or disabled (the calibration's follow)
 * @param {(outcome: object, program: object) => void} [deps.onPlayed] after each play that ended with an outcome (and the program played)
 * @param {string} [deps.prefix] the ids' prefix of this robot's part of the panel ('rb', another linked robot's 'rb2': markup.js)
 * @param {number} [deps.link] this robot's link (1 or 2): the name of its brick emulated in the host
 * @param {() => object|undefined} [deps.start] the start pose the robot connects with (or {problem}); undefined: the arena's, by seed
 * @param {(ast: object) => Promise<object>|null} [deps.simulate] the simulator's result to compare with (default: sim.run alone, by seed)
 * @param {() => void} [deps.playAll] what Play on robot does (several linked robots: each plays its own program at once)
 *   deps.program may answer {problem} too: why this robot has nothing to play
 */
function createRobotPanel({
  root, host, t, language, sim, ghost, program, print, setting, onButtons = () => {}, onPlayed = () => {},
  prefix = 'rb', link = 1, start = () => undefined, simulate = null, playAll = null,
}) {
  // Ids are written as the first robot's (rb-…); another robot's part of the panel has its own prefix.
  const $ = (id) => root.querySelector(`#${prefix}${id.slice(2)}`);
  const howName = `${prefix}-how`;
  const doc = root.ownerDocument;
  const series = createSeries(120);
  const state = {
    connected: null, // the status robot.connect returned
    lastRequest: null, // what Reset reconnects with
    playing: false,
    driving: false,
    robotPath: [],
    simPath: [],
    counts: { turns: 0, bumps: 0 },
  };

  // The status line and each monitor keep how they were worded, so a language or level switch
  // (relabel) says them again in the new words.
  let statusWords = () => t('rbNotConnected');
  const monitorWords = new Map();

  function setStatus(words, kind = '') {
    statusWords = typeof words === 'function' ? words : () => words;
    const status = $('rb-status');
    status.textContent = statusWords();
    status.className = `rb-status ${kind}`;
  }

  /** Shows a monitor's value: `words` answers its text or element, now and after a relabel. */
  function monitor(key, words) {
    const render = typeof words === 'function' ? words : () => words;
    monitorWords.set(key, render);
    const value = render();
    const dd = root.querySelector(`[data-monitor="${key}"] dd`);
    if (typeof value === 'string') dd.textContent = value;
    else dd.replaceChildren(value);
  }

  const yesNo = (v) => (v ? t('rbYes') : t('rbNo'));
  const yesNoWords = (v) => () => yesNo(v);
  const decimal = (value, digits) => new Intl.NumberFormat(language(), { minimumFractionDigits: digits, maximumFractionDigits: digits }).format(value);

  /** A reading's colour in the UI language; the beginner level says no RGB numbers (the expert's keeps them). */
  function colourWords(colour) {
    const name = colour.name === 'unknown' ? t('rbCalNoColour') : colourName(colour.name, language());
    return setting().level === 'beginner' ? name : `${name} (${colour.r}, ${colour.g}, ${colour.b})`;
  }

  // "Tacho" is the NXT's word for its wheel counters: a beginner reads what they count.
  const tachoWord = () => t(setting().level === 'beginner' ? 'rbTachoBeginner' : 'rbTacho');

  function colourValue(colour) {
    const swatch = doc.createElement('span');
    swatch.className = 'rb-swatch';
    swatch.style.background = `rgb(${colour.r}, ${colour.g}, ${colour.b})`;
    const wrap = doc.createElement('span');
    wrap.append(swatch, ` ${colourWords(colour)}`);
    return wrap;
  }

  function showSensors(s) {
    if (s.bumped !== undefined) monitor('bumped', yesNoWords(s.bumped));
    if (s.distanceCm !== undefined) {
      monitor('distance', `${s.distanceCm} cm`);
      series.push(s.distanceCm);
      redrawGraph();
    }
    if (s.colour) monitor('colour', () => colourValue(s.colour));
    if (s.goalReached !== undefined) monitor('goal', yesNoWords(s.goalReached));
    if (s.tacho) monitor('tacho', `${s.tacho.left}° / ${s.tacho.right}°`);
    if (s.pose) showPose(s.pose);
  }

  function showPose(pose) {
    monitor('angle', `${wholeDegrees(pose.heading)}°`);
    const last = state.robotPath[state.robotPath.length - 1];
    if (!last || last.x !== pose.x || last.y !== pose.y || last.heading !== pose.heading) state.robotPath.push(pose);
    redrawGhost();
  }

  function redrawGraph() {
    const canvas = $('rb-graph');
    drawSeries(canvas.getContext('2d'), series.values, { width: canvas.width, height: canvas.height, capacity: series.capacity });
  }

  function redrawGhost() {
    ghost.draw({ arena: setting().arena, simPath: state.simPath, robotPath: state.robotPath });
  }

  function log(text) {
    const item = doc.createElement('li');
    item.textContent = text;
    const list = $('rb-log');
    list.append(item);
    while (list.children.length > 200) list.firstElementChild.remove();
    list.scrollTop = list.scrollHeight;
  }

  function addError(message) {
    const item = doc.createElement('li');
    item.textContent = message;
    $('rb-errors').append(item);
  }

  function showDiagnostics(message) {
    $('rb-diagnostic-message').textContent = message;
    $('rb-hints').replaceChildren(...t('rbHints').map((hint) => Object.assign(doc.createElement('li'), { textContent: hint })));
    $('rb-diagnostics').hidden = false;
  }

  function refreshButtons() {
    const on = Boolean(state.connected);
    $('rb-connect').disabled = state.playing;
    $('rb-disconnect').disabled = !on;
    $('rb-reset').disabled = !on || state.playing || !state.lastRequest;
    $('rb-play').disabled = !on || state.playing || state.driving;
    $('rb-download').disabled = !on || state.playing || state.driving;
    $('rb-run-brick').disabled = !on || state.playing || state.driving;
    $('rb-stop').disabled = !on;
    $('rb-print').disabled = !on || state.playing || state.driving;
    for (const button of root.querySelectorAll('[data-drive]')) {
      button.disabled = !on || (button.dataset.drive !== 'stop' && (state.playing || state.driving));
    }
    onButtons({ busy: state.playing || state.driving, connected: on });
  }

  function how() {
    return root.querySelector(`input[name="${howName}"]:checked`).value;
  }

  function showTargetFields() {
    for (const box of root.querySelectorAll('.rb-target')) box.hidden = box.dataset.how !== how();
  }

  /** The robot.connect params for the form, or null (with a message) when a field is empty. */
  function connectRequest() {
    const { arena, profile, seed } = setting();
    const from = start();
    if (from && from.problem) return { problem: from.problem };
    const common = { arena: JSON.stringify(arena), profile: JSON.stringify(profile || {}), seed, ...(from ? { start: JSON.stringify(from) } : {}) };
    if (how() === 'emulated') return { request: { ...common, emulate: true, speed: Number($('rb-speed').value) }, target: EMULATED };
    if (how() === 'name') {
      const name = $('rb-name').value.trim();
      return name ? { request: { ...common, name }, target: name } : { problem: t('rbNameEmpty') };
    }
    const port = $('rb-port').value.trim();
    return port ? { request: { ...common, port }, target: port } : { problem: t('rbPortEmpty') };
  }

  async function connect(request, target) {
    $('rb-diagnostics').hidden = true;
    if (setting().arena.kind === 'grid') {
      showDiagnostics(t('rbGridArena'));
      return;
    }
    // The brick emulated in the host is named by its link, never by the words of the button that chose it.
    setStatus(() => (target === EMULATED ? t('rbConnectingEmulated', { n: link }) : t('rbConnecting', { target })));
    $('rb-connect').disabled = true;
    try {
      const status = await host.call('robot.connect', request);
      state.connected = { ...status, target };
      state.lastRequest = { request, target };
      state.robotPath = [status.pose];
      state.simPath = [];
      state.counts = { turns: 0, bumps: 0 };
      series.clear();
      const connectedWords = () => (status.kind === 'emulated' ? t('rbConnectedEmulated', { n: link }) : t('rbConnected', { target: status.path }));
      setStatus(connectedWords, 'ok');
      showBattery(status.battery);
      showPose(status.pose);
      log(connectedWords());
      // Only an emulated arena in this host starts afresh; a brick on a table is where a hand left it.
      $('rb-play-message').textContent = status.kind === 'emulated' ? '' : t('rbPlaceAtStart');
    } catch (err) {
      state.connected = null;
      setStatus(() => t('rbFailed', { message: err.message }), 'error');
      showDiagnostics(err.message);
      addError(err.message);
    } finally {
      refreshButtons();
    }
  }

  function showBattery(b) {
    monitor('battery', () => `${decimal(b.millivolts / 1000, 2)} V${b.low ? ` ${t('rbLow')}` : ''}`);
  }

  async function disconnect() {
    try {
      await host.call('robot.disconnect');
    } catch (err) {
      addError(err.message);
    }
    state.connected = null;
    setStatus(() => t('rbNotConnected'));
    refreshButtons();
  }

  async function findPorts() {
    setStatus(() => t('rbSearching'));
    try {
      const ports = await host.call('robot.ports');
      $('rb-port-list').replaceChildren(...ports.map((p) => Object.assign(doc.createElement('option'), {
        value: p.path, label: p.name ? `${p.name} (${p.kind})` : `${p.kind}${p.error ? `: ${t('rbNoAnswer')}` : ''}`,
      })));
      const answering = ports.find((p) => p.name);
      if (answering && !$('rb-port').value) $('rb-port').value = answering.path;
      const found = ports.map((p) => `${p.path}${p.name ? ` (${p.name})` : ''}`).join(', ');
      setStatus(() => found || t('rbNoPorts'));
    } catch (err) {
      setStatus(err.message, 'error');
      addError(err.message);
    }
  }

  async function drive(command) {
    if (!state.connected) return;
    if (command === 'stop') {
      await host.call('robot.stop').catch((err) => addError(err.message));
      log(t('rbStopLog')); // what happened, not the button's words
      return;
    }
    if (state.driving || state.playing) return;
    state.driving = true;
    monitor('moving', yesNoWords(true));
    refreshButtons();
    try {
      const { pose } = await host.call('robot.drive', { command });
      showPose(pose);
      log(t('rbDroveLog', { command: t(DRIVE_WORDS[command]), x: decimal(pose.x, 1), y: decimal(pose.y, 1), heading: wholeDegrees(pose.heading) }));
      // Play starts from where the robot stands, the simulator from the arena's start: say how to line them up again.
      if (state.connected) $('rb-play-message').textContent = state.connected.kind === 'emulated' ? t('rbDrivenEmulated', { reset: t('rbReset') }) : t('rbPlaceAtStart');
    } catch (err) {
      addError(err.message);
    } finally {
      state.driving = false;
      monitor('moving', yesNoWords(false));
      refreshButtons();
    }
  }

  async function printState() {
    try {
      const s = await host.call('robot.sensors');
      showSensors(s);
      log(`${t('rbBumped')} ${yesNo(s.bumped)} · ${t('rbDistance')} ${s.distanceCm} cm · ${t('rbColour')} ${colourWords(s.colour)} · ` +
        `${tachoWord()} ${s.tacho.left}° / ${s.tacho.right}° · ${t('rbAngle')} ${wholeDegrees(s.pose.heading)}° · ${t('rbGoal')} ${yesNo(s.goalReached)}`);
    } catch (err) {
      addError(err.message);
    }
  }

  function onStep(step) {
    monitor('moving', yesNoWords(MOVE_ACTIONS.has(step.action)));
    if (TURN_ACTIONS.has(step.action)) state.counts.turns += 1;
    if (step.bump) state.counts.bumps += 1;
    monitor('turns', String(state.counts.turns));
    monitor('bumps', String(state.counts.bumps));
    monitor('step', String(step.step));
    showSensors({ ...step.sensors, pose: step.pose });
    $('rb-play-message').textContent = t('rbPlaying', { step: step.step });
  }

  const cellWords = (value) => (typeof value === 'boolean' ? yesNo(value) : String(value ?? '–'));

  function showOutcome(outcome, simResult) {
    // The beginner level shows no fitness (score-words.js): the counts a child can check stay.
    const rows = compareOutcomes(outcome, simResult).filter((row) => row.key !== 'fitness' || setting().level !== 'beginner');
    const cell = (value) => Object.assign(doc.createElement('td'), { textContent: cellWords(value) });
    $('rb-outcome-rows').replaceChildren(...rows.map((row) => {
      const tr = doc.createElement('tr');
      tr.dataset.outcome = row.key;
      if (row.same === false) tr.className = 'rb-differs';
      tr.append(Object.assign(doc.createElement('th'), { scope: 'row', textContent: t(row.word) }), cell(row.robot), cell(row.sim));
      return tr;
    }));
    $('rb-outcome').hidden = false;
    const differing = rows.filter((r) => r.same === false).map((r) => t(r.word));
    const summary = outcome.stopped ? t('rbStopped', { steps: outcome.steps })
      : differing.length ? t('rbDiffers', { fields: differing.join(', ') }) : t('rbSame');
    $('rb-play-message').textContent = `${outcome.goalReached ? t('rbPlayedGoal') : t('rbPlayedNoGoal')} ${summary}`;
    log(t('rbOutcomeLog', { fields: rows.map((row) => `${t(row.word)} ${cellWords(row.robot)}`).join(' · ') }));
  }

  /** The workspace program, or null (said in the panel) when there is none to run. */
  function runnableProgram() {
    const ast = program();
    if (ast && ast.problem) { // why this robot has no program to play (robot/mount.js)
      $('rb-play-message').textContent = ast.problem;
      return null;
    }
    if (!ast || (ast.body.length === 0 && ast.procedures.length === 0)) {
      $('rb-play-message').textContent = t('rbNoProgram');
      return null;
    }
    return ast;
  }

  // The host's own words (English, with the port and what the OS said) go to the errors list; the
  // problems a child meets most are said in the UI language.
  const BRICK_PROBLEM_WORDS = { 'nbc-missing': 'rbNeedNbc', disconnected: 'rbRunLost' };
  function onBrickProblem(err, word) {
    const message = BRICK_PROBLEM_WORDS[err.code] ? t(BRICK_PROBLEM_WORDS[err.code]) : t(word, { message: err.message });
    $('rb-play-message').textContent = message;
    addError(err.message);
  }

  // "Download to robot": compiled by nbc on the host, written to the brick and read back.
  async function download() {
    const ast = runnableProgram();
    if (!ast) return;
    state.playing = true;
    refreshButtons();
    try {
      const done = await host.call('robot.download', { program: print(ast), steps: setting().steps });
      $('rb-play-message').textContent = t('rbDownloaded', { file: done.fileName, bytes: done.bytes });
      log(t('rbDownloaded', { file: done.fileName, bytes: done.bytes }));
    } catch (err) {
      onBrickProblem(err, 'rbDownloadFailed');
    } finally {
      state.playing = false;
      refreshButtons();
    }
  }

  async function play({ method = 'robot.play' } = {}) {
    const ast = runnableProgram();
    if (!ast) return;
    const { arena, profile, steps, seed } = setting();
    state.playing = true;
    state.counts = { turns: 0, bumps: 0 };
    state.robotPath = state.robotPath.slice(-1);
    state.simPath = [];
    $('rb-outcome').hidden = true;
    refreshButtons();
    // The simulator's run of the same program and setting: its path is drawn beside the ghost.
    const simulated = ((simulate && simulate(ast)) || sim.run({ program: ast, arena, profile, seed, steps }).then(({ result }) => result)).then((result) => {
      state.simPath = result.path.map(([x, y]) => ({ x, y }));
      redrawGhost();
      return result;
    }, () => null);
    try {
      // On the brick the program runs alone: the counters come from its result file at the end.
      if (method === 'robot.runOnBrick') $('rb-play-message').textContent = t('rbRunningOnBrick');
      const outcome = await host.call(method, method === 'robot.play' ? { program: print(ast), steps, seed } : { program: print(ast), steps });
      // A program on the brick reports its odometry at the end: the real path beside the simulator's.
      if (outcome.path) {
        state.robotPath = outcome.path;
        redrawGhost();
      }
      showOutcome(outcome, await simulated);
      onPlayed(outcome, ast);
    } catch (err) {
      if (err.code === 'goal-at-start') {
        $('rb-play-message').textContent = t('rbGoalAtStart');
        addError(err.message);
      } else {
        onBrickProblem(err, 'rbRunFailed');
      }
    } finally {
      state.playing = false;
      monitor('moving', yesNoWords(false));
      refreshButtons();
    }
  }

  function onDisconnected({ reason, expected }) {
    if (!state.connected) return;
    state.connected = null;
    if (!expected) {
      // In the UI language; the host's reason (its own words: the port, what the OS said) in the errors list.
      setStatus(() => t('rbLost'), 'error');
      showDiagnostics(t('rbLost'));
      addError(`${t('rbLost')} ${reason}`);
    } else {
      setStatus(() => t('rbNotConnected'));
    }
    refreshButtons();
  }

  host.on('robot.sensors', (s) => state.connected && showSensors(s));
  host.on('robot.pose', (pose) => state.connected && showPose(pose));
  host.on('robot.battery', (b) => state.connected && showBattery(b));
  host.on('robot.step', (step) => state.connected && onStep(step));
  host.on('robot.upload', ({ sent, total }) => { if (state.connected) $('rb-play-message').textContent = t('rbDownloading', { sent, total }); });
  host.on('robot.error', ({ message }) => addError(message));
  host.on('robot.disconnected', onDisconnected);
  host.on('disconnected', () => onDisconnected({ reason: t('rbHostGone'), expected: false }));

  for (const radio of root.querySelectorAll(`input[name="${howName}"]`)) radio.addEventListener('change', showTargetFields);
  $('rb-connect-form').addEventListener('submit', (event) => {
    event.preventDefault();
    const { request, target, problem } = connectRequest();
    if (problem) {
      showDiagnostics(problem);
      return;
    }
    connect(request, target);
  });
  $('rb-refresh').addEventListener('click', findPorts);
  $('rb-disconnect').addEventListener('click', disconnect);
  // Reset: connect again with the same target, so the pose (and an emulated arena) starts over,
  // with the profile as calibrated meanwhile.
  $('rb-reset').addEventListener('click', () => {
    if (!state.lastRequest) return;
    connect({ ...state.lastRequest.request, profile: JSON.stringify(setting().profile || {}) }, state.lastRequest.target);
  });
  // With several robots linked, Play on robot starts each one's own program at once (playAll).
  $('rb-play').addEventListener('click', () => (playAll ? playAll() : play()));
  $('rb-download').addEventListener('click', download);
  $('rb-run-brick').addEventListener('click', () => play({ method: 'robot.runOnBrick' }));
  $('rb-stop').addEventListener('click', () => drive('stop'));
  $('rb-print').addEventListener('click', printState);
  $('rb-clear-log').addEventListener('click', () => $('rb-log').replaceChildren());
  $('rb-clear-errors').addEventListener('click', () => $('rb-errors').replaceChildren());
  for (const button of root.querySelectorAll('[data-drive]')) button.addEventListener('click', () => drive(button.dataset.drive));
  root.addEventListener('keydown', (event) => {
    const command = KEY_COMMANDS[event.key];
    const tag = event.target.tagName;
    // Keys typed into a field stay there; space on a focused button presses that button.
    if (!command || !state.connected || /^(INPUT|SELECT|TEXTAREA)$/.test(tag) || (tag === 'BUTTON' && event.key === ' ')) return;
    event.preventDefault();
    drive(command);
  });

  /** Says the status line and the monitors again in the UI's language and level. */
  function relabel() {
    $('rb-status').textContent = statusWords();
    root.querySelector('[data-monitor="tacho"] dt').textContent = tachoWord();
    for (const key of monitorWords.keys()) monitor(key, monitorWords.get(key));
  }

  setStatus(() => t('rbNotConnected'));
  relabel();
  refreshButtons();
  redrawGraph();

  return {
    get state() { return state; },
    play,
    relabel,
    redrawGhost,
    /** Hides the ghost when the panel closes or the arena changes. */
    clearGhost() {
      state.robotPath = state.robotPath.slice(-1);
      state.simPath = [];
      ghost.clear();
    },
  };
}

module.exports = { createRobotPanel, KEY_COMMANDS };
