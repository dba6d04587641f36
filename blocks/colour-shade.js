'use strict';
// A colour shade in a colour slot: a NetLogo number that names no colour (57, a light green), as a
// beginner reads it: a swatch of that shade and its words ("light green", "hellgrün", "vert
// clair"). The number itself is the block's saved state (extraState {number}), so the program,
// its text (`colour-ahead? 57`) and its file keep it exactly; the words are only shown.
const { colourShade } = require('../lang/colours');
const { shadeOf, wrapColourNumber, TENTHS } = require('../lang/approximate-rgb');
const { swatchUri } = require('./icons');

const MUTATOR = 'evobot_colour_shade_state';
const TONE_WORDS = { '-2': 'EVOBOT_SHADE_VERY_DARK', '-1': 'EVOBOT_SHADE_DARK', 1: 'EVOBOT_SHADE_LIGHT', 2: 'EVOBOT_SHADE_VERY_LIGHT' };

/** A shade's words in a message table (Blockly.Msg of the moment): "light green". */
function shadeWords(messages, n) {
  const { name, tone } = colourShade(n);
  const colour = messages[`EVOBOT_COLOUR_${name.toUpperCase()}`] || name;
  return tone === 0 ? colour : messages[TONE_WORDS[tone]].replace('%1', colour);
}

/** The RGB NetLogo draws a colour number in (its palette, to the tenth). */
function shadeRgb(n) {
  return shadeOf(Math.min(TENTHS - 1, Math.round(wrapColourNumber(n) * 10)));
}

/** Registers the block's saved state with a Blockly instance (once): its definition names it as its mutator. */
function defineColourShadeState(Blockly) {
  if (Blockly.Extensions.isRegistered(MUTATOR)) return;
  Blockly.Extensions.registerMutator(MUTATOR, {
    saveExtraState() {
      return { number: this.shadeNumber };
    },
    loadExtraState(state) {
      this.shadeNumber = state.number;
      this.getField('SWATCH').setValue(swatchUri(shadeRgb(state.number)));
      // Blockly.Msg is the current language's: a language switch reloads the blocks (switchLanguage).
      const words = shadeWords(Blockly.Msg, state.number);
      this.getField('SWATCH').setAlt(words);
      this.getField('SHADE').setValue(words);
    },
  });
}

module.exports = { defineColourShadeState, shadeWords, shadeRgb, COLOUR_SHADE_STATE: MUTATOR, TONE_WORDS };
