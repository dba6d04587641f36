'use strict';
// Calibration wizards (thesis: Colour-Sensing and Turn-Angles apps). Colour: put the sensor on
// each arena colour, record its RGB into the profile's colour table, choose how colour-ahead?
// matches (each channel within an RGB tolerance, chapter 3, or the NetLogo colour number within
// a threshold, listing 5.8) and its tolerance or threshold, check a reading. Turns: turn 90° or 360° (or drive 50 cm), measure what the robot really did, and the
// wheel/track values are corrected. Results become the project's profile overrides, which the
// simulator uses as well. At the beginner level the wizard says colours by name, beside a swatch of
// what the sensor read, never as NetLogo numbers or RGB triples (the expert level keeps the numbers).
const { makeProfile } = require('../../../sim/profile');
const { createColourClassifier } = require('../../../sim/colour-sensor');
const { approximateRgbTenths } = require('../../../lang/approximate-rgb');
const { colourName } = require('../../../blocks/messages');

/** The track width that turns `commandedDeg` when the robot turned `measuredDeg` (N = θ·W/D, §7.2). */
function correctedTrackWidth(trackWidthMm, commandedDeg, measuredDeg) {
  return Math.round(trackWidthMm * (commandedDeg / measuredDeg) * 10) / 10;
}

/** The wheel diameter that drives `measuredCm` for `commandedCm` (degrees = cm·360/(π·D)). */
function correctedWheelDiameter(wheelDiameterMm, commandedCm, measuredCm) {
  return Math.round(wheelDiameterMm * (measuredCm / commandedCm) * 10) / 10;
}

/** Overrides with one colour recorded (whole RGB numbers). */
function withColour(overrides, name, { r, g, b }) {
  return { ...overrides, colourTable: { ...(overrides.colourTable || {}), [name]: [r, g, b].map(Math.round) } };
}

const CALIBRATION_HTML = `
    <h3 data-rb-i18n="rbCalibrate"></h3>
    <fieldset class="rb-cal"><legend data-rb-i18n="rbCalColour"></legend>
      <label class="field"><span data-rb-i18n="rbColour"></span><select id="rb-cal-colour"></select></label>
      <button type="button" id="rb-cal-record" data-rb-i18n="rbCalRecord" disabled></button>
      <label class="field" id="rb-cal-matching-field"><span data-rb-i18n="rbCalMatching"></span><select id="rb-cal-matching">
        <option value="rgb" data-rb-i18n="rbCalMatchRgb"></option><option value="netlogo" data-rb-i18n="rbCalMatchNetlogo"></option>
      </select></label>
      <label class="field" id="rb-cal-tolerance-field"><span data-rb-i18n="rbCalTolerance"></span><input id="rb-cal-tolerance" type="number" min="1" max="128" step="1"></label>
      <label class="field" id="rb-cal-threshold-field"><span data-rb-i18n="rbCalThreshold"></span><input id="rb-cal-threshold" type="number" min="0.1" max="140" step="0.1"></label>
      <button type="button" id="rb-cal-check" data-rb-i18n="rbCalCheck" disabled></button>
    </fieldset>
    <fieldset class="rb-cal"><legend data-rb-i18n="rbCalTurns"></legend>
      <button type="button" id="rb-cal-turn90" data-cal-turn="90" disabled>90°</button>
      <button type="button" id="rb-cal-turn360" data-cal-turn="360" disabled>360°</button>
      <button type="button" id="rb-cal-drive50" data-cal-drive="50" disabled>50 cm</button>
      <label class="field"><span data-rb-i18n="rbCalMeasured"></span><input id="rb-cal-measured" type="number" min="1" step="any"></label>
      <button type="button" id="rb-cal-adjust" data-rb-i18n="rbCalAdjust"></button>
    </fieldset>
    <p id="rb-cal-message" class="rb-cal-message" role="status"><span id="rb-cal-swatch" class="rb-cal-swatch" aria-hidden="true" hidden></span><span id="rb-cal-words"></span></p>`;

/** A sensor reading as a CSS colour (the swatch beside the words). */
const readingColour = ({ r, g, b }) => `rgb(${[r, g, b].map((v) => Math.max(0, Math.min(255, Math.round(v)))).join(', ')})`;

/**
 * @param {{root, host, t, overrides: () => object, saveOverrides: (o: object) => void, connected: () => boolean,
 *   level?: () => string}} deps  level: the toolbox level ('beginner': colour names, no numbers); showProfile after it changes
 */
function createCalibration({ root, host, t, overrides, saveOverrides, connected, level = () => 'expert', prefix = 'rb' }) {
  const $ = (id) => root.querySelector(`#${prefix}${id.slice(2)}`); // ids as the first robot's (markup.js robotMarkup)
  let lastTrial = null; // {kind: 'turn'|'drive', amount}
  const beginner = () => level() === 'beginner';
  const language = () => root.ownerDocument.documentElement.lang; // the app sets <html lang>
  /** Says a message; `reading` shows its colour as a swatch before the words. */
  // What the wizard said last: words (a function of the UI language's t) are said again after a
  // language switch; a host's error message stays as it came.
  let said = () => '';
  const say = (words, reading = null) => {
    said = typeof words === 'function' ? words : () => words;
    $('rb-cal-words').textContent = said();
    const swatch = $('rb-cal-swatch');
    swatch.hidden = !reading;
    if (reading) swatch.style.backgroundColor = readingColour(reading);
  };

  function showProfile() {
    const profile = makeProfile(overrides());
    const select = $('rb-cal-colour');
    const chosen = select.value;
    // In the page's language; words.js renames them on a switch.
    select.replaceChildren(...Object.keys(profile.colourTable).map((name) => {
      const option = Object.assign(root.ownerDocument.createElement('option'), { value: name, textContent: colourName(name, language()) });
      option.dataset.rbColour = name;
      return option;
    }));
    if (chosen) select.value = chosen;
    $('rb-cal-tolerance').value = String(profile.colourToleranceRgb);
    $('rb-cal-threshold').value = String(profile.colourNumberThreshold);
    $('rb-cal-matching').value = profile.colourMatching;
    // Only the setting of the chosen rule is shown; beginners keep the project's rule and see no
    // NetLogo or RGB numbers (neither its threshold nor its tolerance).
    $('rb-cal-matching-field').hidden = beginner();
    $('rb-cal-tolerance-field').hidden = profile.colourMatching !== 'rgb' || beginner();
    $('rb-cal-threshold-field').hidden = profile.colourMatching !== 'netlogo' || beginner();
  }

  async function reading() {
    return (await host.call('robot.sensors')).colour;
  }

  async function record() {
    const name = $('rb-cal-colour').value;
    try {
      const c = await reading();
      saveOverrides(withColour(overrides(), name, c));
      const named = () => colourName(name, language());
      say(() => (beginner() ? t('rbCalRecordedBeginner', { name: named() }) : t('rbCalRecorded', { name: named(), r: c.r, g: c.g, b: c.b })), c);
    } catch (err) {
      say(err.message);
    }
  }

  async function check() {
    try {
      const c = await reading();
      const profile = makeProfile(overrides());
      const seen = createColourClassifier(profile).classify([c.r, c.g, c.b]);
      const name = () => (seen === 'unknown' ? t('rbCalNoColour') : colourName(seen, language()));
      if (beginner()) say(() => t('rbCalSeesBeginner', { name: name() }), c);
      else if (profile.colourMatching === 'netlogo') say(() => t('rbCalSeesNumber', { name: name(), r: c.r, g: c.g, b: c.b, number: approximateRgbTenths(c.r, c.g, c.b) / 10 }), c);
      else say(() => t('rbCalSees', { name: name(), r: c.r, g: c.g, b: c.b }), c);
    } catch (err) {
      say(err.message);
    }
  }

  function setTolerance() {
    const value = Number($('rb-cal-tolerance').value);
    const ok = Number.isInteger(value) && value >= 1 && value <= 128;
    $('rb-cal-tolerance').setAttribute('aria-invalid', String(!ok));
    if (!ok) {
      say(() => t('rbCalBadTolerance'));
      return;
    }
    saveOverrides({ ...overrides(), colourToleranceRgb: value });
  }

  function setMatching() {
    saveOverrides({ ...overrides(), colourMatching: $('rb-cal-matching').value });
    showProfile();
  }

  function setThreshold() {
    const value = Number($('rb-cal-threshold').value);
    const ok = value > 0 && value <= 140;
    $('rb-cal-threshold').setAttribute('aria-invalid', String(!ok));
    if (!ok) {
      say(() => t('rbCalBadThreshold'));
      return;
    }
    saveOverrides({ ...overrides(), colourNumberThreshold: value });
  }

  async function trial(kind, amount) {
    try {
      await host.call('robot.drive', kind === 'turn' ? { command: 'left', amount } : { command: 'forward', amount });
      lastTrial = { kind, amount };
      say(() => t(kind === 'turn' ? 'rbCalMeasureTurn' : 'rbCalMeasureDrive', { amount }));
    } catch (err) {
      say(err.message);
    }
  }

  function adjust() {
    const measured = Number($('rb-cal-measured').value);
    if (!lastTrial || !(measured > 0)) {
      $('rb-cal-measured').setAttribute('aria-invalid', 'true');
      say(() => t('rbCalBadMeasured'));
      return;
    }
    $('rb-cal-measured').setAttribute('aria-invalid', 'false');
    const profile = makeProfile(overrides());
    if (lastTrial.kind === 'turn') {
      const trackWidthMm = correctedTrackWidth(profile.trackWidthMm, lastTrial.amount, measured);
      saveOverrides({ ...overrides(), trackWidthMm });
      say(() => t('rbCalTrack', { value: trackWidthMm }));
    } else {
      const wheelDiameterMm = correctedWheelDiameter(profile.wheelDiameterMm, lastTrial.amount, measured);
      saveOverrides({ ...overrides(), wheelDiameterMm });
      say(() => t('rbCalWheel', { value: wheelDiameterMm }));
    }
  }

  $('rb-cal-record').addEventListener('click', record);
  $('rb-cal-check').addEventListener('click', check);
  $('rb-cal-tolerance').addEventListener('change', setTolerance);
  $('rb-cal-matching').addEventListener('change', setMatching);
  $('rb-cal-threshold').addEventListener('change', setThreshold);
  for (const b of root.querySelectorAll('[data-cal-turn]')) b.addEventListener('click', () => trial('turn', Number(b.dataset.calTurn)));
  for (const b of root.querySelectorAll('[data-cal-drive]')) b.addEventListener('click', () => trial('drive', Number(b.dataset.calDrive)));
  $('rb-cal-adjust').addEventListener('click', adjust);
  showProfile();

  return {
    showProfile,
    /** The UI language changed: the last words again, in it. */
    relabel() {
      $('rb-cal-words').textContent = said();
    },
    /** Enables the buttons that need the robot. */
    refresh(busy) {
      for (const id of ['rb-cal-record', 'rb-cal-check', 'rb-cal-turn90', 'rb-cal-turn360', 'rb-cal-drive50']) $(id).disabled = !connected() || busy;
    },
  };
}

module.exports = { createCalibration, correctedTrackWidth, correctedWheelDiameter, withColour, CALIBRATION_HTML };
