'use strict';
// Loads the real Blockly (core, built-in blocks, English) for jsdom tests. Blockly's Node
// entry requires jsdom itself to fake a document; jest's environment already has one, and
// jsdom's own ESM dependencies cannot load under jest, so that require is stubbed.
jest.mock('jsdom', () => ({}));
// jsdom has no canvas: Blockly measures label widths with one and falls back without it. Say
// "no context" quietly instead of jsdom's not-implemented error on every measurement.
if (typeof HTMLCanvasElement !== 'undefined') HTMLCanvasElement.prototype.getContext = () => null;
const Blockly = require('blockly');
const { defineBlocks, setLocale } = require('../../../blocks');

setLocale(Blockly, 'en');
defineBlocks(Blockly);

module.exports = Blockly;
