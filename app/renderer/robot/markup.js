'use strict';
const { CALIBRATION_HTML } = require('./calibration');
// The robot panel's elements (words from words.js via data-rb-i18n; no user text goes through
// innerHTML: messages, port names and log lines are set as text by panel.js).

const MONITORS = [
  ['bumped', 'rbBumped'], ['distance', 'rbDistance'], ['colour', 'rbColour'], ['moving', 'rbMoving'],
  ['tacho', 'rbTacho'], ['angle', 'rbAngle'], ['battery', 'rbBattery'], ['goal', 'rbGoal'],
  ['turns', 'rbTurns'], ['bumps', 'rbBumps'], ['step', 'rbStep'],
];

const DRIVE_BUTTONS = [
  ['forward', 'rbForward', '▲'], ['left', 'rbLeft', '◀'], ['stop', 'rbDriveStop', '■'], ['right', 'rbRight', '▶'],
  ['backward', 'rbBackward', '▼'], ['forward-until-bump', 'rbUntilBump', '⇡'],
];

const monitorRows = () => MONITORS.map(([key, word]) => `
      <div data-monitor="${key}"><dt data-rb-i18n="${word}"></dt><dd>–</dd></div>`).join('');

const driveButtons = () => DRIVE_BUTTONS.map(([command, word, glyph]) => `
      <button type="button" data-drive="${command}" class="rb-drive-${command}" data-rb-i18n-aria="${word}" disabled><span aria-hidden="true">${glyph}</span> <span data-rb-i18n="${word}"></span></button>`).join('');

const PANEL_HTML = `
  <div class="rb-head">
    <h2 data-rb-i18n="rbTitle"></h2>
    <p id="rb-status" class="rb-status" role="status" aria-live="polite"></p>
  </div>
  <form id="rb-connect-form" class="rb-connect" novalidate>
    <fieldset><legend data-rb-i18n="rbHow"></legend>
      <label><input type="radio" name="rb-how" value="port" checked> <span data-rb-i18n="rbByPort"></span></label>
      <label><input type="radio" name="rb-how" value="name"> <span data-rb-i18n="rbByName"></span></label>
      <label><input type="radio" name="rb-how" value="emulated"> <span data-rb-i18n="rbEmulated"></span></label>
    </fieldset>
    <div class="rb-target" data-how="port">
      <label class="field"><span data-rb-i18n="rbPort"></span><input id="rb-port" list="rb-port-list" autocomplete="off" spellcheck="false"></label>
      <datalist id="rb-port-list"></datalist>
      <button type="button" id="rb-refresh" data-rb-i18n="rbRefresh"></button>
    </div>
    <div class="rb-target" data-how="name" hidden>
      <label class="field"><span data-rb-i18n="rbName"></span><input id="rb-name" value="NXT" maxlength="15" spellcheck="false"></label>
    </div>
    <div class="rb-target" data-how="emulated" hidden>
      <label class="field"><span data-rb-i18n="rbSpeed"></span>
        <select id="rb-speed"><option value="1">1×</option><option value="5" selected>5×</option><option value="20">20×</option></select></label>
    </div>
    <div class="rb-buttons">
      <button type="submit" id="rb-connect" class="go" data-rb-i18n-aria="rbConnect"><span data-rb-i18n="rbConnect"></span></button>
      <button type="button" id="rb-disconnect" data-rb-i18n="rbDisconnect" disabled></button>
      <button type="button" id="rb-reset" data-rb-i18n="rbReset" disabled></button>
    </div>
    <div id="rb-diagnostics" class="rb-diagnostics" hidden>
      <p id="rb-diagnostic-message" class="rb-error" role="alert"></p>
      <strong data-rb-i18n="rbHintsTitle"></strong>
      <ul id="rb-hints"></ul>
    </div>
    <details class="rb-pairing" id="rb-pairing"><summary data-rb-i18n="rbPairing"></summary>
      <h3 data-rb-i18n="rbPairLinux"></h3><p data-rb-i18n="rbPairLinuxText"></p>
      <h3 data-rb-i18n="rbPairWindows"></h3><p data-rb-i18n="rbPairWindowsText"></p>
      <h3 data-rb-i18n="rbPairMac"></h3><p data-rb-i18n="rbPairMacText"></p>
    </details>
  </form>
  <section class="rb-monitors" aria-labelledby="rb-monitors-title">
    <h3 id="rb-monitors-title" data-rb-i18n="rbMonitors"></h3>
    <dl id="rb-monitor-list" class="rb-monitor-list">${monitorRows()}
    </dl>
    <canvas id="rb-graph" class="rb-graph" width="360" height="90" role="img" data-rb-i18n-aria="rbGraph"></canvas>
  </section>
  <section class="rb-drive" aria-labelledby="rb-drive-title" tabindex="0" id="rb-drive-pad">
    <h3 id="rb-drive-title" data-rb-i18n="rbDrive"></h3>
    <div class="rb-pad">${driveButtons()}
    </div>
    <p class="small" data-rb-i18n="rbKeysHint"></p>
  </section>
  <section class="rb-play">
    <div class="rb-buttons">
      <button type="button" id="rb-play" class="big go" data-rb-i18n-aria="rbPlay" disabled><span data-rb-i18n="rbPlay"></span></button>
      <button type="button" id="rb-stop" class="big stop" data-rb-i18n-aria="rbStop" disabled><span data-rb-i18n="rbStop"></span></button>
    </div>
    <div class="rb-buttons rb-on-brick">
      <button type="button" id="rb-download" data-rb-i18n-aria="rbDownload" disabled><span data-rb-i18n="rbDownload"></span></button>
      <button type="button" id="rb-run-brick" class="go" data-rb-i18n-aria="rbRunOnBrick" disabled><span data-rb-i18n="rbRunOnBrick"></span></button>
    </div>
    <p id="rb-play-message" class="rb-play-message" role="status"></p>
    <table id="rb-outcome" class="rb-outcome" hidden>
      <caption data-rb-i18n="rbOutcome"></caption>
      <thead><tr><th></th><th scope="col" data-rb-i18n="rbOnRobot"></th><th scope="col" data-rb-i18n="rbInSim"></th></tr></thead>
      <tbody id="rb-outcome-rows"></tbody>
    </table>
  </section>
  <section class="rb-calibration">${CALIBRATION_HTML}
  </section>
  <section class="rb-log-box">
    <h3 data-rb-i18n="rbLog"></h3>
    <ol id="rb-log" class="rb-log" aria-live="off"></ol>
    <div class="rb-buttons">
      <button type="button" id="rb-print" data-rb-i18n="rbPrint" disabled></button>
      <button type="button" id="rb-clear-log" data-rb-i18n="rbClearLog"></button>
    </div>
    <h3 data-rb-i18n="rbErrors"></h3>
    <ul id="rb-errors" class="rb-errors"></ul>
    <button type="button" id="rb-clear-errors" data-rb-i18n="rbClearErrors"></button>
  </section>`;

/**
 * The panel's markup for one linked robot: the first robot's ids start `rb-`, another one's
 * `<prefix>-` (rb2-…), so each robot's monitors, drive pad and calibration are its own.
 */
function robotMarkup(prefix = 'rb') {
  if (prefix === 'rb') return PANEL_HTML;
  return PANEL_HTML
    .replace('<h2 data-rb-i18n="rbTitle">', '<h2 data-rb-i18n="rbSecondTitle">')
    .replace(/\b(id|list|aria-labelledby|for)="rb-/g, `$1="${prefix}-`)
    .replace(/name="rb-how"/g, `name="${prefix}-how"`);
}

module.exports = { PANEL_HTML, robotMarkup, DRIVE_BUTTONS };
