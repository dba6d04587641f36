'use strict';
// Which file names a project may have, shared by the host (which refuses the others) and the
// renderer (which makes names from titles). Pure: no DOM, no Node built-ins.
const { hasHidden } = require('../lang/visible-text');

// Names Windows reserves for devices, whatever the extension: CON.evobot cannot be created there.
const RESERVED_WINDOWS = /^(con|prn|aux|nul|com[0-9¹²³]|lpt[0-9¹²³])(\.|$)/i;

/**
 * A project file name relative to the projects folder: no folders, no dot files, no control or
 * bidi characters (a right-to-left override makes 'evil\u202Etov.evobot' read as another name),
 * no name Windows reserves.
 */
function isProjectName(value) {
  return typeof value === 'string' && value.length <= 120
    && /^[^/\\:*?"<>|\0.][^/\\:*?"<>|\0]*\.evobot$/.test(value) && !hasHidden(value) && !RESERVED_WINDOWS.test(value);
}

module.exports = { isProjectName, RESERVED_WINDOWS };
