'use strict';
// The robot panel's wiring in jsdom with a scripted host: diagnostics, monitors from events,
// the outcome beside the simulator's, a lost link, and the calibration wizards' arithmetic.
const { createRobotPanel } = require('../../../app/renderer/robot/panel');
const { PANEL_HTML } = require('../../../app/renderer/robot/markup');
const { createRobotWords, WORDS } = require('../../../app/renderer/robot/words');
const { createCalibration, correctedTrackWidth, correctedWheelDiameter } = require('../../../app/renderer/robot/calibration');
const { compareOutcomes } = require('../../../app/renderer/robot/outcome');
const { getArena } = require('../../../sim/arenas');
const { createEmitter } = require('../../../nxt-bridge/emitter');
const lang = require('../../../lang');

// jsdom has no canvas: the graph draws on a context that records nothing.
HTMLCanvasElement.prototype.getContext = () => new Proxy({}, { get: () => () => {} });

const OUTCOME = { goalReached: true, steps: 12, moves: 8, turns: 4, obstaclesDetected: 2, bumps: 0, stopped: false, fitness: { maze: 290 }, pose: { x: 1, y: 2, heading: 90 } };
const flush = () => new Promise((r) => setTimeout(r, 0));

function setup({ answers = {}, language = 'en', level, link } = {}) {
  document.body.innerHTML = '<section id="root"></section>';
  const root = document.getElementById('root');
  root.innerHTML = PANEL_HTML;
  const hub = createEmitter();
  const calls = [];
  const host = {
    on: hub.on,
    call: jest.fn(async (method, params) => {
      calls.push({ method, params });
      const answer = answers[method];
      if (answer instanceof Error) throw answer;
      return typeof answer === 'function' ? answer(params) : answer;
    }),
  };
  const ghost = { draw: jest.fn(), clear: jest.fn() };
  const sim = { run: jest.fn(async () => ({ result: { ...OUTCOME, path: [[0, 0, 0], [5, 0, 0]] } })) };
  const i18n = { language };
  const words = createRobotWords(i18n);
  words.apply(root);
  const project = { arena: getArena('maze1'), profile: {}, steps: 12, seed: 0, level };
  const panel = createRobotPanel({
    root, host, t: words.t, language: words.language, sim, ghost, program: () => lang.parse('forward left'), print: lang.print, setting: () => project, link,
  });
  return { root, hub, host, calls, ghost, sim, panel, project, words, i18n, $: (id) => root.querySelector(`#${id}`) };
}

const CONNECTED = { path: '/dev/rfcomm0', kind: 'serial', goal: 'colour', battery: { millivolts: 7200, low: false }, pose: { x: 10, y: 20, heading: 0 } };

async function connectByPort(s, port = '/dev/rfcomm0') {
  s.$('rb-port').value = port;
  s.$('rb-connect-form').dispatchEvent(new Event('submit', { cancelable: true }));
  await flush();
}

describe('robot panel', () => {
  test('an empty port asks for one; a failed connection shows the message and what to check', async () => {
    const err = Object.assign(new Error('could not connect to port /dev/rfcomm9: no such file'), { code: 'connect-failed' });
    const s = setup({ answers: { 'robot.connect': err } });
    s.$('rb-connect-form').dispatchEvent(new Event('submit', { cancelable: true }));
    expect(s.$('rb-diagnostic-message').textContent).toMatch(/Type or pick a port first/);
    expect(s.calls).toEqual([]);
    await connectByPort(s, '/dev/rfcomm9');
    expect(s.$('rb-diagnostics').hidden).toBe(false);
    expect(s.$('rb-diagnostic-message').textContent).toBe(err.message);
    expect(s.root.querySelectorAll('#rb-hints li').length).toBe(WORDS.en.rbHints.length);
    expect(s.$('rb-status').textContent).toMatch(/^Could not connect/);
    expect(s.$('rb-play').disabled).toBe(true);
    expect(s.calls[0].params).toMatchObject({ port: '/dev/rfcomm9', seed: 0 });
    expect(JSON.parse(s.calls[0].params.arena).name).toBe('maze1');
  });

  test('connected: monitors follow the events, play shows the steps and both outcomes', async () => {
    const s = setup({ answers: { 'robot.connect': CONNECTED, 'robot.play': async () => {
      s.hub.emit('robot.step', { step: 1, action: 'forward', pose: { x: 15, y: 20, heading: 0 }, bump: false, sensors: { distanceCm: 42, goalReached: false } });
      s.hub.emit('robot.step', { step: 2, action: 'left', pose: { x: 15, y: 20, heading: 90 }, bump: false, sensors: { distanceCm: 30, goalReached: false, colour: { r: 237, g: 237, b: 49, name: 'yellow' } } });
      return OUTCOME;
    } } });
    await connectByPort(s);
    expect(s.$('rb-status').textContent).toBe('Connected to /dev/rfcomm0.');
    expect(s.$('rb-play-message').textContent).toBe(WORDS.en.rbPlaceAtStart); // a real brick is where a hand left it
    expect(s.root.querySelector('[data-monitor="battery"] dd').textContent).toBe('7.20 V');
    s.hub.emit('robot.sensors', {
      bumped: true, distanceCm: 12, colour: { r: 1, g: 2, b: 3, name: 'black' }, goalReached: false, tacho: { left: 143, right: -349 }, pose: CONNECTED.pose,
    });
    expect(s.root.querySelector('[data-monitor="bumped"] dd').textContent).toBe('yes');
    expect(s.root.querySelector('[data-monitor="tacho"] dd').textContent).toBe('143° / -349°'); // live, not only on Print state
    expect(s.root.querySelector('[data-monitor="colour"] dd').textContent).toBe(' black (1, 2, 3)'); // the expert's numbers (no level)
    s.$('rb-play').click();
    expect(s.$('rb-play').disabled).toBe(true);
    for (let i = 0; i < 5; i++) await flush();
    const play = s.calls.find((c) => c.method === 'robot.play');
    expect(play.params).toEqual({ program: 'forward\nleft\n', steps: 12, seed: 0 });
    expect(s.root.querySelector('[data-monitor="step"] dd').textContent).toBe('2');
    expect(s.root.querySelector('[data-monitor="turns"] dd').textContent).toBe('1');
    expect(s.root.querySelector('[data-monitor="angle"] dd').textContent).toBe('90°');
    expect(s.panel.state.robotPath.map((p) => [p.x, p.heading])).toEqual([[10, 0], [15, 0], [15, 90]]);
    expect(s.panel.state.simPath).toEqual([{ x: 0, y: 0 }, { x: 5, y: 0 }]);
    expect(s.$('rb-outcome').hidden).toBe(false);
    expect(s.root.querySelector('[data-outcome="moves"]').textContent).toBe('moves88');
    expect(s.root.querySelector('[data-outcome="fitness"]').textContent).toBe('fitness290290'); // the expert's (no level: all rows)
    expect(s.$('rb-play-message').textContent).toBe('The robot reached the goal. The robot did the same as the simulator.');
    expect(s.$('rb-play').disabled).toBe(false);
    const lastGhost = s.ghost.draw.mock.calls[s.ghost.draw.mock.calls.length - 1][0];
    expect(lastGhost.robotPath.length).toBe(3);
  });

  test('a robot still on the goal is asked to go back to the start, in the panel\'s words', async () => {
    const onGoal = Object.assign(new Error('the goal is already reached before step 1: ...'), { code: 'goal-at-start' });
    const s = setup({ answers: { 'robot.connect': CONNECTED, 'robot.play': onGoal } });
    await connectByPort(s);
    s.$('rb-play').click();
    for (let i = 0; i < 5; i++) await flush();
    expect(s.$('rb-play-message').textContent).toBe(WORDS.en.rbGoalAtStart);
    expect(s.$('rb-errors').textContent).toMatch(/already reached before step 1/);
    expect(s.$('rb-play').disabled).toBe(false);
  });

  test('Run on robot (no cable) downloads and runs on the brick: its counters beside the simulator\'s', async () => {
    const s = setup({ answers: { 'robot.connect': CONNECTED, 'robot.runOnBrick': async () => {
      s.hub.emit('robot.upload', { sent: 118, total: 4858 });
      expect(s.$('rb-play-message').textContent).toBe('Downloading to the robot… 118 of 4858 bytes');
      return OUTCOME;
    } } });
    await connectByPort(s);
    expect(s.$('rb-run-brick').disabled).toBe(false);
    s.$('rb-run-brick').click();
    expect(s.$('rb-run-brick').disabled).toBe(true);
    for (let i = 0; i < 5; i++) await flush();
    expect(s.calls.find((c) => c.method === 'robot.runOnBrick').params).toEqual({ program: 'forward\nleft\n', steps: 12 });
    expect(s.root.querySelector('[data-outcome="turns"]').textContent).toBe('turns44');
    expect(s.$('rb-play-message').textContent).toBe('The robot reached the goal. The robot did the same as the simulator.');
  });

  test('Download to robot says where the program is; without nbc it says how to install it', async () => {
    const s = setup({ answers: { 'robot.connect': CONNECTED, 'robot.download': { fileName: 'evobot.rxe', bytes: 4858, freeFlash: 100000 } } });
    await connectByPort(s);
    s.$('rb-download').click();
    for (let i = 0; i < 3; i++) await flush();
    expect(s.$('rb-play-message').textContent).toBe('evobot.rxe is on the robot (4858 bytes); start it from the brick’s menu.');
    const missing = Object.assign(new Error('robot.download: nbc not found: install nbc (Debian: apt-get install nbc) …'), { code: 'nbc-missing' });
    const t = setup({ answers: { 'robot.connect': CONNECTED, 'robot.download': missing } });
    await connectByPort(t);
    t.$('rb-download').click();
    for (let i = 0; i < 3; i++) await flush();
    expect(t.$('rb-play-message').textContent).toBe(WORDS.en.rbNeedNbc);
    expect(t.$('rb-download').disabled).toBe(false);
  });

  test('an unexpected disconnect says so, lists the error and disables the robot buttons', async () => {
    const s = setup({ answers: { 'robot.connect': CONNECTED } });
    await connectByPort(s);
    expect(s.root.querySelector('[data-drive="forward"]').disabled).toBe(false);
    s.hub.emit('robot.disconnected', { reason: '/dev/rfcomm0 went away', expected: false });
    expect(s.$('rb-status').textContent).toBe('The robot connection was lost.');
    expect(s.$('rb-errors').textContent).toMatch(/went away/);
    expect(s.root.querySelector('[data-drive="forward"]').disabled).toBe(true);
    expect(s.$('rb-play').disabled).toBe(true);
    // In German the status is German throughout; the host's reason is in the errors list.
    const de = setup({ language: 'de', answers: { 'robot.connect': CONNECTED } });
    await connectByPort(de);
    de.hub.emit('robot.disconnected', { reason: '/dev/rfcomm0 went away', expected: false });
    expect(de.$('rb-status').textContent).toBe('Die Verbindung zum Roboter ist weg.');
    expect(de.$('rb-errors').textContent).toBe('Die Verbindung zum Roboter ist weg. /dev/rfcomm0 went away');
  });

  test('a run whose link is lost says so in the UI language; the host\'s own words go to the errors list', async () => {
    const closed = Object.assign(new Error('the connection to the NXT is closed: /dev/rfcomm0 went away'), { code: 'disconnected' });
    const s = setup({ language: 'de', answers: { 'robot.connect': CONNECTED, 'robot.play': closed } });
    await connectByPort(s);
    s.$('rb-play').click();
    for (let i = 0; i < 5; i++) await flush();
    expect(s.$('rb-play-message').textContent).toBe(WORDS.de.rbRunLost);
    expect(s.$('rb-errors').textContent).toContain('the connection to the NXT is closed');
  });

  test('arrow keys drive while the panel has the focus, not while typing in a field', async () => {
    const s = setup({ answers: { 'robot.connect': CONNECTED, 'robot.drive': { interrupted: false, pose: { x: 10, y: 20, heading: 90 } } } });
    await connectByPort(s);
    s.$('rb-drive-pad').dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', bubbles: true }));
    s.$('rb-port').dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowUp', bubbles: true }));
    await flush();
    expect(s.calls.filter((c) => c.method === 'robot.drive').map((c) => c.params)).toEqual([{ command: 'left' }]);
  });

  test('at the beginner level the outcome table leaves the fitness out', async () => {
    const s = setup({ answers: { 'robot.connect': CONNECTED, 'robot.play': OUTCOME } });
    s.project.level = 'beginner';
    await connectByPort(s);
    s.$('rb-play').click();
    for (let i = 0; i < 5; i++) await flush();
    expect(s.$('rb-outcome').hidden).toBe(false);
    expect([...s.root.querySelectorAll('[data-outcome]')].map((tr) => tr.dataset.outcome)).toEqual(['goalReached', 'steps', 'moves', 'turns', 'obstaclesDetected', 'bumps']);
  });

  test('outcomes are compared field by field', () => {
    const rows = compareOutcomes(OUTCOME, { ...OUTCOME, moves: 9 });
    expect(rows.filter((r) => !r.same).map((r) => r.key)).toEqual(['moves']);
    expect(compareOutcomes(OUTCOME, null).every((r) => r.same === null)).toBe(true);
  });
});

describe('the panel\'s words in the UI language (issue 12\'s classroom walk)', () => {
  const EMULATED = { path: 'emulated', kind: 'emulated', goal: 'marker', battery: { millivolts: 7800, low: false }, pose: { x: 10, y: 20, heading: 0 } };
  const VIOLET = { r: 143, g: 0, b: 255, name: 'violet' };
  const monitorText = (s, key) => s.root.querySelector(`[data-monitor="${key}"] dd`).textContent;
  const logLines = (s) => [...s.root.querySelectorAll('#rb-log li')].map((li) => li.textContent);

  async function tryWithoutRobot(s) {
    s.root.querySelector('input[name="rb-how"][value="emulated"]').checked = true;
    s.$('rb-connect-form').dispatchEvent(new Event('submit', { cancelable: true }));
    await flush();
  }

  test('beginner: the colour monitor says the colour\'s name in the UI language beside a swatch, no numbers; the expert keeps the RGB', async () => {
    const s = setup({ language: 'de', level: 'beginner', answers: { 'robot.connect': CONNECTED } });
    await connectByPort(s);
    s.hub.emit('robot.sensors', { colour: VIOLET, bumped: false, goalReached: true });
    expect(monitorText(s, 'colour')).toBe(' violett');
    expect(s.root.querySelector('[data-monitor="colour"] .rb-swatch').style.background).toBe('rgb(143, 0, 255)');
    expect(monitorText(s, 'bumped')).toBe('nein');
    expect(monitorText(s, 'battery')).toBe('7,20 V'); // a German decimal comma
    const tachoLabel = () => s.root.querySelector('[data-monitor="tacho"] dt').textContent;
    expect(tachoLabel()).toBe('Räder gedreht (links / rechts)'); // not the NXT's word, Tacho
    s.hub.emit('robot.sensors', { colour: { r: 9, g: 9, b: 9, name: 'unknown' } });
    expect(monitorText(s, 'colour')).toBe(` ${WORDS.de.rbCalNoColour}`);

    // A language switch (the mount's relabel) says every monitor again, before the next reading.
    s.hub.emit('robot.sensors', { colour: VIOLET });
    s.i18n.language = 'fr';
    s.panel.relabel();
    expect(monitorText(s, 'colour')).toBe(' violet');
    expect(monitorText(s, 'goal')).toBe('oui');
    expect(monitorText(s, 'battery')).toBe('7,20 V');
    expect(s.$('rb-status').textContent).toBe('Connecté à /dev/rfcomm0.');
    // So does a level switch: the expert sees the numbers.
    s.project.level = 'expert';
    s.panel.relabel();
    expect(monitorText(s, 'colour')).toBe(' violet (143, 0, 255)');
    expect(tachoLabel()).toBe(WORDS.fr.rbTacho);
  });

  test('"Try without a robot" connects to a brick with a name of its own in the status and the log, in every language', async () => {
    const expected = {
      en: 'Connected to the robot in the computer (NXT 1).',
      de: 'Verbunden mit dem Roboter im Computer (NXT 1).',
      fr: 'Connecté au robot dans l’ordinateur (NXT 1).',
    };
    for (const language of ['en', 'de', 'fr']) {
      const s = setup({ language, level: 'beginner', answers: { 'robot.connect': EMULATED } });
      await tryWithoutRobot(s);
      expect(s.calls[0].params).toMatchObject({ emulate: true });
      expect(s.$('rb-status').textContent).toBe(expected[language]);
      expect(s.$('rb-status').textContent).not.toContain(WORDS[language].rbEmulated); // not the button's words
      expect(logLines(s)).toEqual([expected[language]]); // not "Connected to emulated."
    }
    const second = setup({ language: 'de', link: 2, answers: { 'robot.connect': EMULATED } }); // NXT 2's part names its own brick
    await tryWithoutRobot(second);
    expect(second.$('rb-status').textContent).toBe('Verbunden mit dem Roboter im Computer (NXT 2).');
  });

  test('the log says drives, printed states and outcomes in the UI language, with no JSON and, at beginner, no RGB', async () => {
    const s = setup({ language: 'de', level: 'beginner', answers: {
      'robot.connect': EMULATED,
      'robot.drive': { interrupted: false, pose: { x: 12.5, y: 20, heading: 90 } },
      'robot.sensors': { bumped: false, distanceCm: 12, colour: VIOLET, goalReached: false, tacho: { left: 10, right: 10 }, pose: { x: 12.5, y: 20, heading: 90 } },
      'robot.play': OUTCOME,
      'robot.stop': { stopped: true },
    } });
    await tryWithoutRobot(s);
    s.root.querySelector('[data-drive="forward"]').click();
    await flush();
    // Driven away from the start, the robot would play from elsewhere than the simulator: the panel says how to start over.
    expect(s.$('rb-play-message').textContent).toBe('Du bist mit dem Roboter vom Start weggefahren: Drücke „Roboter neu starten“, bevor du abspielst, damit er dort startet, wo der Simulator startet.');
    s.$('rb-print').click();
    await flush();
    s.$('rb-play').click();
    for (let i = 0; i < 5; i++) await flush();
    const [, drove, printed, outcome] = logLines(s);
    expect(drove).toBe('Vorwärts → x 12,5 y 20,0 90°');
    expect(printed).toContain('Farbe violett ·');
    expect(printed).not.toMatch(/143|violet /);
    expect(outcome).toBe('Ergebnis: Ziel erreicht ja · Schritte 12 · Fahrten 8 · Drehungen 4 · Hindernisse 2 · Stöße 0');
    expect(s.$('rb-play-message').textContent).toBe(`Der Roboter hat das Ziel erreicht. ${WORDS.de.rbSame}`);
    s.$('rb-stop').click();
    await flush();
    expect(logLines(s).at(-1)).toBe('Der Roboter hat angehalten (die Motoren laufen aus).'); // what happened, not the button's "Roboter anhalten"
    s.$('rb-reset').click(); // Start the robot over: it connects again, on the start
    for (let i = 0; i < 3; i++) await flush();
    expect(s.calls.filter((c) => c.method === 'robot.connect')).toHaveLength(2);
    expect(s.$('rb-play-message').textContent).toBe('');
    // Nothing the panel wrote in German is an English word of its own.
    const shown = [s.$('rb-status').textContent, s.$('rb-play-message').textContent, ...logLines(s),
      ...[...s.root.querySelectorAll('[data-monitor] dd')].map((dd) => dd.textContent)].join(' | ');
    expect(shown).not.toMatch(/\b(emulated|forward|yes|no|goal|steps|moves|bumps|violet|low)\b|[{}"]/);
  });
});

describe('calibration wizards', () => {
  test('turn and distance corrections follow N = θ·W/D', () => {
    expect(correctedTrackWidth(155, 360, 340)).toBeCloseTo(164.1, 1); // turned too little: a wider track turns further
    expect(correctedTrackWidth(155, 90, 90)).toBe(155);
    expect(correctedWheelDiameter(40, 50, 52)).toBeCloseTo(41.6, 1); // went too far: the wheels are bigger
  });

  test('records a colour and corrects the track width into the profile overrides', async () => {
    document.body.innerHTML = `<section id="cal">${require('../../../app/renderer/robot/calibration').CALIBRATION_HTML}</section>`;
    const root = document.getElementById('cal');
    let overrides = { motorPower: 60 };
    const calls = [];
    const host = { call: async (method, params) => {
      calls.push({ method, params });
      return method === 'robot.sensors' ? { colour: { r: 200, g: 40, b: 30, name: 'red' } } : { pose: { x: 0, y: 0, heading: 0 } };
    } };
    const t = createRobotWords({ language: 'en' }).t;
    const cal = createCalibration({ root, host, t, connected: () => true, overrides: () => overrides, saveOverrides: (o) => { overrides = o; } });
    cal.refresh(false);
    root.querySelector('#rb-cal-colour').value = 'red';
    root.querySelector('#rb-cal-record').click();
    await flush();
    expect(overrides).toEqual({ motorPower: 60, colourTable: { red: [200, 40, 30] } });
    root.querySelector('#rb-cal-adjust').click();
    expect(root.querySelector('#rb-cal-message').textContent).toMatch(/First turn or drive/);
    root.querySelector('#rb-cal-turn360').click();
    await flush();
    expect(calls[calls.length - 1]).toEqual({ method: 'robot.drive', params: { command: 'left', amount: 360 } });
    root.querySelector('#rb-cal-measured').value = '340';
    root.querySelector('#rb-cal-adjust').click();
    expect(overrides.trackWidthMm).toBeCloseTo(164.1, 1);
    expect(root.querySelector('#rb-cal-message').textContent).toBe('Track width is now 164.1 mm.');
    root.querySelector('#rb-cal-tolerance').value = '500';
    root.querySelector('#rb-cal-tolerance').dispatchEvent(new Event('change'));
    expect(overrides.colourToleranceRgb).toBeUndefined();
    expect(root.querySelector('#rb-cal-tolerance').getAttribute('aria-invalid')).toBe('true');
  });

  test('sets colour matching to listing 5.8 (NetLogo colour number within a threshold) and back', async () => {
    document.body.innerHTML = `<section id="cal">${require('../../../app/renderer/robot/calibration').CALIBRATION_HTML}</section>`;
    const root = document.getElementById('cal');
    let overrides = {};
    const host = { call: async () => ({ colour: { r: 100, g: 190, b: 80, name: 'green' } }) };
    const words = createRobotWords({ language: 'en' });
    const cal = createCalibration({ root, host, t: words.t, connected: () => true, overrides: () => overrides, saveOverrides: (o) => { overrides = o; } });
    words.apply(root);
    cal.refresh(false);
    const field = (id) => root.querySelector(`#${id}`);
    expect([field('rb-cal-matching').value, field('rb-cal-tolerance-field').hidden, field('rb-cal-threshold-field').hidden]).toEqual(['rgb', false, true]);
    expect([...field('rb-cal-matching').options].map((o) => o.textContent)).toEqual(['RGB tolerance (chapter 3)', 'NetLogo colour number (listing 5.8)']);
    field('rb-cal-matching').value = 'netlogo';
    field('rb-cal-matching').dispatchEvent(new Event('change'));
    expect(overrides).toEqual({ colourMatching: 'netlogo' });
    expect([field('rb-cal-tolerance-field').hidden, field('rb-cal-threshold-field').hidden, field('rb-cal-threshold').value]).toEqual([true, false, '3']);
    field('rb-cal-threshold').value = '0';
    field('rb-cal-threshold').dispatchEvent(new Event('change'));
    expect(field('rb-cal-threshold').getAttribute('aria-invalid')).toBe('true');
    expect(field('rb-cal-message').textContent).toBe('The threshold is a number above 0 and at most 140.');
    field('rb-cal-threshold').value = '2.5';
    field('rb-cal-threshold').dispatchEvent(new Event('change'));
    expect(overrides).toEqual({ colourMatching: 'netlogo', colourNumberThreshold: 2.5 });
    field('rb-cal-check').click();
    await flush();
    expect(field('rb-cal-message').textContent).toBe('The sensor sees green (100, 190, 80), NetLogo colour 55.5.');
    field('rb-cal-matching').value = 'rgb';
    field('rb-cal-matching').dispatchEvent(new Event('change'));
    expect(overrides.colourMatching).toBe('rgb');
    expect(field('rb-cal-tolerance-field').hidden).toBe(false);
  });

  test('at the beginner level it says colours by name beside a swatch of the reading, no NetLogo or RGB numbers', async () => {
    document.body.innerHTML = `<section id="cal">${require('../../../app/renderer/robot/calibration').CALIBRATION_HTML}</section>`;
    document.documentElement.lang = 'de';
    const root = document.getElementById('cal');
    let overrides = { colourMatching: 'netlogo' };
    let level = 'beginner';
    let reading = { r: 100, g: 190, b: 80 };
    const host = { call: async () => ({ colour: reading }) };
    const words = createRobotWords({ language: 'de' });
    const cal = createCalibration({ root, host, t: words.t, connected: () => true, level: () => level, overrides: () => overrides, saveOverrides: (o) => { overrides = o; } });
    words.apply(root);
    cal.refresh(false);
    const field = (id) => root.querySelector(`#${id}`);
    const shown = () => [...root.querySelectorAll('label.field')].filter((l) => !l.hidden).map((l) => l.textContent).join(' ');
    expect([field('rb-cal-matching-field').hidden, field('rb-cal-threshold-field').hidden]).toEqual([true, true]);
    expect(shown()).not.toMatch(/NetLogo/);
    field('rb-cal-check').click();
    await flush();
    expect(field('rb-cal-message').textContent).toBe('Der Sensor sieht grün.');
    expect([field('rb-cal-swatch').hidden, field('rb-cal-swatch').style.backgroundColor]).toEqual([false, 'rgb(100, 190, 80)']);
    field('rb-cal-colour').value = 'green';
    field('rb-cal-record').click();
    await flush();
    expect(overrides.colourTable).toEqual({ green: [100, 190, 80] });
    expect(field('rb-cal-message').textContent).toBe('Gemerkt: grün.');
    reading = { r: 250, g: 0, b: 250 }; // near no colour of the table
    field('rb-cal-check').click();
    await flush();
    expect(field('rb-cal-message').textContent).toBe('Der Sensor sieht keine Farbe, die er kennt.');
    reading = { r: 100, g: 190, b: 80 };
    // The expert level shows the rule, its threshold and the numbers again.
    level = 'expert';
    cal.showProfile();
    expect([field('rb-cal-matching-field').hidden, field('rb-cal-threshold-field').hidden]).toEqual([false, false]);
    field('rb-cal-check').click();
    await flush();
    expect(field('rb-cal-message').textContent).toBe('Der Sensor sieht grün (100, 190, 80), NetLogo-Farbe 55.5.');
    // Under the RGB rule the beginner sees no tolerance number either; the expert does.
    overrides = { colourMatching: 'rgb' };
    cal.showProfile();
    expect(field('rb-cal-tolerance-field').hidden).toBe(false);
    level = 'beginner';
    cal.showProfile();
    expect(field('rb-cal-tolerance-field').hidden).toBe(true);
    expect(shown()).not.toMatch(/RGB/);
    document.documentElement.lang = 'en';
  });

  test('the words exist in English, German and French', () => {
    const keys = Object.keys(WORDS.en).sort();
    expect(Object.keys(WORDS.de).sort()).toEqual(keys);
    expect(Object.keys(WORDS.fr).sort()).toEqual(keys);
  });
});
