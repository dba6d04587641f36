'use strict';
// A toolbox (blocks/' toolbox JSON) cut down to the block types a lesson or challenge allows:
// blocks outside them are dropped, and so are categories left empty (the dynamic Variables and
// My blocks categories stay only when their blocks are allowed).
const DYNAMIC = { EVOBOT_VARIABLES: 'variables_set', EVOBOT_PROCEDURES: 'procedures_defnoreturn' };

/** @param {{contents: object[]}} toolboxJson  @param {Set<string>} types */
function restrictToolbox(toolboxJson, types) {
  const keep = (item) => {
    if (item.kind === 'block') return types.has(item.type) ? item : null;
    if (item.kind !== 'category') return item;
    if (item.custom) return types.has(DYNAMIC[item.custom]) ? item : null;
    const contents = item.contents.map(keep).filter(Boolean);
    return contents.some((c) => c.kind === 'block') ? { ...item, contents } : null;
  };
  return { ...toolboxJson, contents: toolboxJson.contents.map(keep).filter(Boolean) };
}

module.exports = { restrictToolbox };
