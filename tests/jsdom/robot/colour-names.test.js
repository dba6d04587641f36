'use strict';
// The calibration's colour drop-down names colours as the blocks do, in the UI language, and
// follows a language switch (the robot panel's words relabel it).
const { createCalibration, CALIBRATION_HTML } = require('../../../app/renderer/robot/calibration');
const { createRobotWords } = require('../../../app/renderer/robot/words');
const { colourName } = require('../../../blocks/messages');
const BLOCKS = { en: require('../../../blocks/msg/en.json'), de: require('../../../blocks/msg/de.json'), fr: require('../../../blocks/msg/fr.json') };

test('colourName reads the blocks\' colour words, English for an unknown language, the name itself for an unknown colour', () => {
  expect(colourName('sky', 'de')).toBe(BLOCKS.de.EVOBOT_COLOUR_SKY);
  expect(colourName('sky', 'fr')).toBe(BLOCKS.fr.EVOBOT_COLOUR_SKY);
  expect(colourName('sky', 'en')).toBe('sky blue');
  expect(colourName('red', 'xx')).toBe(BLOCKS.en.EVOBOT_COLOUR_RED);
  expect(colourName('chartreuse', 'de')).toBe('chartreuse');
});

test('the calibration lists the colour table in the page\'s language and renames it on a switch', () => {
  document.documentElement.lang = 'de';
  document.body.innerHTML = `<section id="cal">${CALIBRATION_HTML}</section>`;
  const root = document.getElementById('cal');
  const i18n = { language: 'de' };
  const words = createRobotWords(i18n);
  createCalibration({ root, host: { call: async () => ({}) }, t: words.t, connected: () => false, overrides: () => ({}), saveOverrides: () => {} });
  const options = () => [...root.querySelectorAll('#rb-cal-colour option')];
  expect(options().length).toBeGreaterThan(3);
  for (const option of options()) expect(option.textContent).toBe(colourName(option.value, 'de'));
  expect(options().find((o) => o.value === 'red').textContent).toBe(BLOCKS.de.EVOBOT_COLOUR_RED);

  i18n.language = 'fr';
  words.apply(root);
  for (const option of options()) expect(option.textContent).toBe(colourName(option.value, 'fr'));
  expect(options().find((o) => o.value === 'red').textContent).toBe(BLOCKS.fr.EVOBOT_COLOUR_RED);
});
