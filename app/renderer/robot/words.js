'use strict';
// The robot panel's words: the rb… messages of the app's catalogues (app/renderer/msg/*.json).
// Elements name them with data-rb-i18n (text), data-rb-i18n-aria (aria-label); the language is the app's.
const { createPanelWords, catalogueSlice } = require('../panel-words');
const { colourName } = require('../../../blocks/messages');

const WORDS = catalogueSlice(/^rb[A-Z]/);

/** @param {{language: string}} i18n the app's i18n (its language is followed live) */
function createRobotWords(i18n) {
  const words = createPanelWords(i18n, 'rb');
  return {
    ...words,
    language: () => i18n.language,
    /** Relabels the marked elements, and the colour options (data-rb-colour) with the blocks' colour names. */
    apply(root) {
      words.apply(root);
      for (const option of root.querySelectorAll('option[data-rb-colour]')) option.textContent = colourName(option.dataset.rbColour, i18n.language);
    },
  };
}

module.exports = { createRobotWords, WORDS };
