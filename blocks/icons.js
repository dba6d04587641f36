'use strict';
// Inline SVG icons for the blocks, drawn here and shipped as data-URIs so the editor never
// needs the network. White strokes read well on every block colour of both themes.

const STROKE = 'fill="none" stroke="#fff" stroke-width="3" stroke-linecap="round" stroke-linejoin="round"';

// Each icon is the inner SVG of a 32×32 viewBox.
const ICON_SHAPES = {
  forward: `<path ${STROKE} d="M16 27V6M7 14l9-9 9 9"/>`,
  backward: `<path ${STROKE} d="M16 5v21M7 18l9 9 9-9"/>`,
  left: `<path ${STROKE} d="M24 27V15a6 6 0 0 0-6-6H7M12 4 7 9l5 5"/>`,
  right: `<path ${STROKE} d="M8 27V15a6 6 0 0 1 6-6h11M20 4l5 5-5 5"/>`,
  'turn-around': `<path ${STROKE} d="M9 27V13a7 7 0 0 1 14 0v9M18 18l5 5 5-5"/>`,
  stop: `<path fill="#fff" d="M11 3h10l8 8v10l-8 8H11l-8-8V11z"/><rect x="10" y="14" width="12" height="4" fill="#c0392b"/>`,
  'forward-until-bump': `<path ${STROKE} d="M4 16h17M15 10l6 6-6 6M27 5v22"/>`,
  wait: `<circle ${STROKE} cx="16" cy="17" r="11"/><path ${STROKE} d="M16 10v7l5 3"/>`,
  beep: `<path fill="#fff" d="M5 12h6l7-6v20l-7-6H5z"/><path ${STROKE} d="M22 11a7 7 0 0 1 0 10M25 7a12 12 0 0 1 0 18"/>`,
  'obstacle-ahead?': `<path ${STROKE} d="M4 16h9M9 11l5 5-5 5"/><rect x="20" y="5" width="8" height="22" rx="2" fill="#fff"/>`,
  'bumped?': `<path fill="#fff" d="M16 2l3 8 8-3-4 8 7 4-8 2 2 9-8-5-8 5 2-9-8-2 7-4-4-8 8 3z"/>`,
  distance: `<path ${STROKE} d="M4 16h24M4 10v12M28 10v12M9 16v-3M14 16v-4M19 16v-3M24 16v-4"/>`,
  'colour-ahead?': `<path fill="#fff" d="M16 3c5 7 9 11 9 16a9 9 0 0 1-18 0c0-5 4-9 9-16z"/>`,
  colour: `<circle cx="11" cy="12" r="7" fill="#fff"/><circle cx="21" cy="12" r="7" fill="#fff" opacity=".75"/><circle cx="16" cy="21" r="7" fill="#fff" opacity=".5"/>`,
  'moving?': `<circle ${STROKE} cx="16" cy="16" r="11"/><circle fill="#fff" cx="16" cy="16" r="3"/><path ${STROKE} d="M16 5v6M16 21v6M5 16h6M21 16h6"/>`,
  'food-ahead?': `<path fill="#fff" d="M16 9c-4-3-11-2-11 6 0 6 5 13 11 11 6 2 11-5 11-11 0-8-7-9-11-6z"/><path ${STROKE} d="M16 9c0-3 1-5 4-6"/>`,
  terminate: `<rect x="6" y="6" width="20" height="20" rx="3" fill="#fff"/><path ${STROKE.replace('#fff', '#c0392b')} d="M11 11l10 10M21 11 11 21"/>`,
  heading: `<path ${STROKE} d="M5 26h22M5 26 22 9M14 26a9 9 0 0 0-3-6"/>`,
  tacho: `<circle ${STROKE} cx="16" cy="16" r="11"/><path ${STROKE} d="M16 16l6-6M9 16h2M16 9v2M23 16h-2"/>`,
  'error?': `<path fill="#fff" d="M16 3 30 28H2z"/><path stroke="#c0392b" stroke-width="3" stroke-linecap="round" d="M16 12v7M16 23.5v.5"/>`,
  'goal-reached?': `<path ${STROKE} d="M7 29V4"/><path fill="#fff" d="M8 5h17l-4 5 4 5H8z"/>`,
  program: `<path fill="#fff" d="M9 5l18 11-18 11z"/>`,
  forever: `<path ${STROKE} d="M10 11a6 6 0 1 0 0 10c3 0 9-10 12-10a6 6 0 1 1 0 10c-3 0-9-10-12-10z"/>`,
};

/** The data-URI of an icon (`name` is a language word or a block role such as 'program'). */
function iconUri(name) {
  const shape = ICON_SHAPES[name];
  if (!shape) throw new Error(`no icon drawn for '${name}'`);
  const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="32" height="32" viewBox="0 0 32 32">${shape}</svg>`;
  return 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(svg);
}

/** A round colour swatch for the colour dropdown, outlined so white and black both show. */
function swatchUri(rgb) {
  const [r, g, b] = rgb;
  const svg = '<svg xmlns="http://www.w3.org/2000/svg" width="24" height="24" viewBox="0 0 24 24">' +
    `<circle cx="12" cy="12" r="10" fill="rgb(${r},${g},${b})" stroke="#333" stroke-width="2"/></svg>`;
  return 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(svg);
}

function hasIcon(name) {
  return Object.prototype.hasOwnProperty.call(ICON_SHAPES, name);
}

module.exports = { iconUri, swatchUri, hasIcon };
