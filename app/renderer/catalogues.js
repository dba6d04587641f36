'use strict';
// The UI's words, one catalogue per language, for the whole app and its panels.
const CATALOGUES = {
  en: require('./msg/en.json'),
  de: require('./msg/de.json'),
  fr: require('./msg/fr.json'),
};

module.exports = { CATALOGUES };
