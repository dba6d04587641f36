'use strict';
// The toolbox levels, on their own so the CLI can name them without loading every block definition.
const LEVELS = ['beginner', 'expert'];

module.exports = { LEVELS };
