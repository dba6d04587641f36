'use strict';
// Blockly's own words plus the Evobot blocks' words (blocks/msg/<language>.json) for one
// language; English fills any key a translation lacks.
const CORE = {
  en: require('blockly/msg/en'),
  de: require('blockly/msg/de'),
  fr: require('blockly/msg/fr'),
};
const BLOCKS = {
  en: require('../../blocks/msg/en.json'),
  de: require('../../blocks/msg/de.json'),
  fr: require('../../blocks/msg/fr.json'),
};

function blocklyMessages(language) {
  const lang = CORE[language] ? language : 'en';
  return { ...CORE.en, ...BLOCKS.en, ...CORE[lang], ...BLOCKS[lang] };
}

module.exports = { blocklyMessages };
