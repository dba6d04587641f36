'use strict';
// Block records of the sensing category, in toolbox order.
const { swatchUri } = require('../icons');
const { DEFAULT_PROFILE } = require('../../sim/profile');
const { COLOUR_NAMES } = require('../../lang/colours');
const { STROKE } = require('./parts');
const { primitiveRecords } = require('./primitive');
const { COLOUR_NAME_EXTENSION } = require('../colour-name');
const { COLOUR_SHADE_STATE } = require('../colour-shade');

const COLOURS = new Set(COLOUR_NAMES);

/** Colour names in NetLogo order, each shown as a swatch whose alt text is its translated name. */
function colourOptions() {
  return COLOUR_NAMES.map((name) => [
    { src: swatchUri(DEFAULT_PROFILE.colourTable[name]), width: 24, height: 24, alt: `%{BKY_EVOBOT_COLOUR_${name.toUpperCase()}}` },
    name,
  ]);
}

module.exports = [
  ...primitiveRecords('obstacle-ahead?', {
    level: 'beginner', icon: `<path ${STROKE} d="M4 16h9M9 11l5 5-5 5"/><rect x="20" y="5" width="8" height="22" rx="2" fill="#fff"/>`,
  }),
  ...primitiveRecords('bumped?', { level: 'expert', icon: '<path fill="#fff" d="M16 2l3 8 8-3-4 8 7 4-8 2 2 9-8-5-8 5 2-9-8-2 7-4-4-8 8 3z"/>' }),
  ...primitiveRecords('distance', { level: 'expert', icon: `<path ${STROKE} d="M4 16h24M4 10v12M28 10v12M9 16v-3M14 16v-4M19 16v-3M24 16v-4"/>` }),
  ...primitiveRecords('colour-ahead?', { level: 'beginner', icon: '<path fill="#fff" d="M16 3c5 7 9 11 9 16a9 9 0 0 1-18 0c0-5 4-9 9-16z"/>' }),
  ...primitiveRecords('colour', {
    level: 'expert',
    icon: '<circle cx="11" cy="12" r="7" fill="#fff"/><circle cx="21" cy="12" r="7" fill="#fff" opacity=".75"/><circle cx="16" cy="21" r="7" fill="#fff" opacity=".5"/>',
  }),
  ...primitiveRecords('colour-number', {
    level: 'expert', icon: `<path fill="#fff" d="M11 3c4 6 8 10 8 14a8 8 0 0 1-16 0c0-4 4-8 8-14z"/><path ${STROKE} d="M22 17h8M22 24h8M25 13l-1 15M29 13l-1 15"/>`,
  }),
  ...primitiveRecords('moving?', {
    level: 'expert', icon: `<circle ${STROKE} cx="16" cy="16" r="11"/><circle fill="#fff" cx="16" cy="16" r="3"/><path ${STROKE} d="M16 5v6M16 21v6M5 16h6M21 16h6"/>`,
  }),
  ...primitiveRecords('heading', { level: 'expert', icon: `<path ${STROKE} d="M5 26h22M5 26 22 9M14 26a9 9 0 0 0-3-6"/>` }),
  ...primitiveRecords('tacho', { level: 'expert', icon: `<circle ${STROKE} cx="16" cy="16" r="11"/><path ${STROKE} d="M16 16l6-6M9 16h2M16 9v2M23 16h-2"/>` }),
  ...primitiveRecords('error?', {
    level: 'expert', icon: '<path fill="#fff" d="M16 3 30 28H2z"/><path stroke="#c0392b" stroke-width="3" stroke-linecap="round" d="M16 12v7M16 23.5v.5"/>',
  }),
  ...primitiveRecords('food-ahead?', {
    level: 'expert',
    icon: `<path fill="#fff" d="M16 9c-4-3-11-2-11 6 0 6 5 13 11 11 6 2 11-5 11-11 0-8-7-9-11-6z"/><path ${STROKE} d="M16 9c0-3 1-5 4-6"/>`,
  }),
  ...primitiveRecords('goal-reached?', { level: 'expert', icon: `<path ${STROKE} d="M7 29V4"/><path fill="#fff" d="M8 5h17l-4 5 4 5H8z"/>` }),
  {
    type: 'evobot_colour_pick',
    word: '<colour name>',
    category: 'sensing',
    level: 'expert',
    role: 'expression',
    json: {
      type: 'evobot_colour_pick',
      message0: '%1',
      args0: [{ type: 'field_dropdown', name: 'COLOUR', options: colourOptions() }],
      extensions: [COLOUR_NAME_EXTENSION], // the colour's name beside its swatch (colour-name.js)
      output: 'Colour',
      style: 'evobot_sensing',
      tooltip: '%{BKY_EVOBOT_COLOUR_VALUE_TOOLTIP}',
    },
    shadows: {},
    shadowFields: (expr) => (expr.type === 'Colour' && COLOURS.has(expr.name) ? { COLOUR: expr.name } : null),
    ast: 'Colour',
    fromAst(node, to) {
      if (!COLOURS.has(node.name)) throw new TypeError(`unknown colour '${node.name}'`);
      return to.block(node, 'evobot_colour_pick', () => ({ fields: { COLOUR: node.name } }));
    },
    toAst(block, from) {
      const colour = (block.fields || {}).COLOUR;
      if (!COLOURS.has(colour)) throw from.error(block, `'${colour}' is not a colour name (${[...COLOURS].join(', ')})`);
      return from.node(block, { type: 'Colour', name: colour });
    },
  },
  {
    // A NetLogo number that names no colour (57), in a colour slot where the level reads words:
    // nameColourNumbers marks it `shade: true`. Never in the toolbox; it reads back as the number.
    type: 'evobot_colour_shade',
    word: '<colour shade>',
    category: 'sensing',
    level: null,
    role: 'expression',
    json: {
      type: 'evobot_colour_shade',
      message0: '%1 %2',
      args0: [
        { type: 'field_image', name: 'SWATCH', src: swatchUri([128, 128, 128]), width: 24, height: 24, alt: '' },
        { type: 'field_label', name: 'SHADE', text: '', class: 'evobotColourName' },
      ],
      mutator: COLOUR_SHADE_STATE, // the number, as extraState (colour-shade.js)
      output: 'Colour',
      style: 'evobot_sensing',
      tooltip: '%{BKY_EVOBOT_COLOUR_SHADE_TOOLTIP}',
    },
    shadows: {},
    ast: 'Number',
    matches: (node) => node.shade === true,
    fromAst: (node, to) => to.block(node, 'evobot_colour_shade', () => ({ extraState: { number: node.value } })),
    toAst(block, from) {
      const number = (block.extraState || {}).number;
      if (typeof number !== 'number' || !Number.isFinite(number)) throw from.error(block, `extraState.number must be a colour number, got ${JSON.stringify(number)}`);
      return from.node(block, { type: 'Number', value: number });
    },
  },
];
