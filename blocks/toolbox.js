'use strict';
// The toolbox: categories of blocks at two levels. Beginners see a handful of blocks,
// experts see every block. Variables and procedures are dynamic categories filled by the
// callbacks setupWorkspace (blocks/index.js) registers (Blockly's own ones would offer
// blocks the language lacks, such as "change by" and procedures with results).
const { shadowInputs } = require('./shadows');
const { PRIMITIVE_BLOCKS, STRUCTURE_BLOCKS } = require('./words');
const { searchBlockTypes } = require('./search');

const { LEVELS } = require('./levels');

// The beginner's handful: drive, turn, look ahead, decide, repeat.
const BEGINNER_BLOCKS = new Set([
  'evobot_program', 'evobot_forward', 'evobot_backward', 'evobot_left', 'evobot_right',
  'evobot_obstacle_ahead', 'evobot_colour_ahead', 'evobot_ifelse', 'evobot_repeat',
]);

// Static categories in toolbox order. Each lists its primitives (from the language's table)
// and then its structure blocks; the program hat leads its category.
const STATIC_CATEGORIES = ['motion', 'sensing', 'sound', 'control', 'operators'];

function categoryBlockTypes(category) {
  const types = [...PRIMITIVE_BLOCKS, ...STRUCTURE_BLOCKS]
    .filter((b) => b.category === category && b.inToolbox !== false)
    .map((b) => b.type);
  return types.includes('evobot_program') ? ['evobot_program', ...types.filter((t) => t !== 'evobot_program')] : types;
}

// Dynamic categories (expert only): their flyouts list the workspace's own variables and procedures.
const DYNAMIC_CATEGORIES = [
  { category: 'variables', custom: 'EVOBOT_VARIABLES' },
  { category: 'procedures', custom: 'EVOBOT_PROCEDURES' },
];

function checkLevel(level) {
  if (!LEVELS.includes(level)) throw new Error(`unknown toolbox level '${level}' (expected ${LEVELS.join(' or ')})`);
}

/** The block types offered at a level, in toolbox order; experts' end with the variable and procedure blocks. */
function toolboxBlockTypes(level = 'expert') {
  checkLevel(level);
  const types = STATIC_CATEGORIES.flatMap(categoryBlockTypes)
    .filter((type) => level === 'expert' || BEGINNER_BLOCKS.has(type));
  if (level === 'expert') types.push('variables_set', 'variables_get', 'procedures_defnoreturn', 'procedures_callnoreturn');
  return types;
}

/** One toolbox block entry, its inputs filled with their default shadows. */
function blockEntry(type) {
  const inputs = shadowInputs(type);
  return Object.keys(inputs).length ? { kind: 'block', type, inputs } : { kind: 'block', type };
}

function categoryEntry(category, extra) {
  return { kind: 'category', name: `%{BKY_EVOBOT_CAT_${category.toUpperCase()}}`, categorystyle: `evobot_${category}`, ...extra };
}

/**
 * The Blockly toolbox JSON for a level. With `search`, a first category lists the level's
 * blocks whose words (in `locale`) match it; the app refreshes the toolbox as the child types.
 */
function toolbox({ level = 'expert', search = '', locale = 'en' } = {}) {
  const offered = new Set(toolboxBlockTypes(level));
  const contents = [];
  if (search.trim()) {
    const found = searchBlockTypes(search, [...offered], { locale });
    contents.push({
      kind: 'category', name: '%{BKY_EVOBOT_CAT_SEARCH}', categorystyle: 'evobot_search', expanded: true,
      contents: found.length ? found.map(blockEntry) : [{ kind: 'label', text: '%{BKY_EVOBOT_SEARCH_NOTHING}' }],
    });
  }
  for (const category of STATIC_CATEGORIES) {
    const entries = categoryBlockTypes(category).filter((type) => offered.has(type)).map(blockEntry);
    if (entries.length) contents.push(categoryEntry(category, { contents: entries }));
  }
  if (level === 'expert') {
    for (const { category, custom } of DYNAMIC_CATEGORIES) contents.push(categoryEntry(category, { custom }));
  }
  return { kind: 'categoryToolbox', contents };
}

module.exports = { toolbox, toolboxBlockTypes, blockEntry, LEVELS };
