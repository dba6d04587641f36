'use strict';
// Two themes as plain JSON (Blockly.inject accepts a theme definition object): bright,
// child-friendly colours, and a high-contrast variant with dark fills, white text and
// bold outlines. Built-in blocks we use (numbers, true/false, variables, procedures)
// get styles here too, so both themes cover every block in the toolbox.

const CATEGORIES = ['motion', 'sensing', 'sound', 'control', 'operators', 'variables', 'procedures'];

const BRIGHT = {
  motion: '#4c97ff', sensing: '#2fa8d0', sound: '#9966ff', control: '#ffab19',
  operators: '#40bf4a', variables: '#ff8c1a', procedures: '#ff6680', hat: '#ffbf00',
};

// Dark, strongly separated hues: white text on each has a contrast ratio above 7:1.
const HIGH_CONTRAST = {
  motion: '#0a3d91', sensing: '#005f73', sound: '#4b1d8f', control: '#7a3b00',
  operators: '#135e1b', variables: '#8a2b00', procedures: '#8c0038', hat: '#5c4400',
};

function styleSet(colours, highContrast) {
  const block = (colour) => ({
    colourPrimary: colour,
    colourSecondary: highContrast ? '#000000' : lighten(colour),
    colourTertiary: highContrast ? '#ffffff' : darken(colour),
    hat: '',
  });
  const blockStyles = {};
  for (const name of CATEGORIES) blockStyles[`evobot_${name}`] = block(colours[name]);
  blockStyles.evobot_hat = { ...block(colours.hat), hat: 'cap' };
  // Blockly's own blocks that are part of our toolbox.
  blockStyles.math_blocks = block(colours.operators);
  blockStyles.logic_blocks = block(colours.operators);
  blockStyles.variable_blocks = block(colours.variables);
  blockStyles.procedure_blocks = block(colours.procedures);
  const categoryStyles = {};
  for (const name of CATEGORIES) categoryStyles[`evobot_${name}`] = { colour: colours[name] };
  categoryStyles.evobot_search = { colour: colours.hat };
  return { blockStyles, categoryStyles };
}

function mix(hex, target, amount) {
  const channels = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
  return '#' + channels
    .map((c) => Math.round(c + (target - c) * amount).toString(16).padStart(2, '0'))
    .join('');
}
const lighten = (hex) => mix(hex, 255, 0.35);
const darken = (hex) => mix(hex, 0, 0.3);

const FONT = { family: 'sans-serif', weight: 'bold', size: 14 };

/** The theme definition for Blockly.inject; `highContrast` picks the accessible variant. */
function themeDefinition({ highContrast = false } = {}) {
  const { blockStyles, categoryStyles } = styleSet(highContrast ? HIGH_CONTRAST : BRIGHT, highContrast);
  return {
    name: highContrast ? 'evobot-high-contrast' : 'evobot',
    base: 'classic',
    blockStyles,
    categoryStyles,
    componentStyles: highContrast
      ? {
        workspaceBackgroundColour: '#000000', toolboxBackgroundColour: '#000000',
        toolboxForegroundColour: '#ffffff', flyoutBackgroundColour: '#1a1a1a',
        flyoutForegroundColour: '#ffffff', flyoutOpacity: 1, scrollbarColour: '#ffffff',
        insertionMarkerColour: '#ffff00', insertionMarkerOpacity: 0.6,
        markerColour: '#ffff00', cursorColour: '#ffff00', selectedGlowColour: '#ffff00',
      }
      : {
        workspaceBackgroundColour: '#f9f9ff', toolboxBackgroundColour: '#ffffff',
        toolboxForegroundColour: '#333333', flyoutBackgroundColour: '#eef1f8', flyoutOpacity: 1,
      },
    fontStyle: highContrast ? { ...FONT, size: 16 } : FONT,
    startHats: true,
  };
}

module.exports = { themeDefinition, CATEGORIES };
