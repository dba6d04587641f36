'use strict';
// Locked blocks: a child marks blocks that evolution must keep; evolution fills in the rest.
// The workspace program becomes the start rule of a grammar: locked statements as fixed text,
// and each hole (a run of unlocked statements, an empty branch, a procedure body) the toolbox
// grammar's <statements>. Standard GE reads no codon for a one-alternative rule, so every
// phenotype keeps the locked text as it is.
const { print } = require('../../../lang');
const { grammarFromObject, grammarToBnf } = require('../../../evolver');
const { FieldError } = require('./settings');

const LOCK_MARK = 'evobot-locked'; // the block's `data`, saved with the workspace
const HOLE = 'evobot-hole'; // a placeholder call the printer writes as a word
const BODY_KEYS = ['then', 'else', 'body'];

/** Ids of the locked blocks in a Blockly workspace JSON. */
function lockedBlockIds(workspaceJson) {
  const ids = new Set();
  const walk = (block) => {
    if (!block) return;
    if (block.data === LOCK_MARK) ids.add(block.id);
    for (const input of Object.values(block.inputs || {})) walk(input.block);
    if (block.next) walk(block.next.block);
  };
  for (const block of (workspaceJson && workspaceJson.blocks && workspaceJson.blocks.blocks) || []) walk(block);
  return ids;
}

const countLocked = (workspaceJson) => lockedBlockIds(workspaceJson).size;

/** The program with every unlocked part replaced by a hole statement. */
function withHoles(ast, locked) {
  const keeps = (stmt) => locked.has(stmt.id) || BODY_KEYS.some((key) => Array.isArray(stmt[key]) && stmt[key].some(keeps));
  const hole = { type: 'Call', name: HOLE, args: [] };
  const body = (list) => {
    const out = [];
    for (const stmt of list) {
      if (keeps(stmt)) out.push(statement(stmt));
      else if (out[out.length - 1] !== hole) out.push(hole);
    }
    return out.length ? out : [hole];
  };
  const statement = (stmt) => {
    const copy = { ...stmt };
    for (const key of BODY_KEYS) if (Array.isArray(stmt[key])) copy[key] = body(stmt[key]);
    return copy;
  };
  return { ...ast, body: body(ast.body), procedures: ast.procedures.map((p) => ({ ...p, body: body(p.body) })) };
}

/**
 * The BNF text of the toolbox grammar whose start rule is the child's program with its locked
 * blocks fixed and its holes left to evolution.
 * @param {Object} ast the workspace program (nodes carry block ids)
 * @param {Object} workspaceJson the workspace (where the lock marks are)
 * @param {{start, rules}} toolboxObject the toolbox grammar object (blocks/level-grammar.js)
 */
function lockedGrammarText(ast, workspaceJson, toolboxObject) {
  const locked = lockedBlockIds(workspaceJson);
  if (locked.size === 0) throw new FieldError('use-locks', 'No block is locked yet: right-click a block and choose "Lock for evolution".');
  const text = print(withHoles(ast, locked));
  const symbols = [];
  text.split(HOLE).forEach((part, i) => {
    if (i > 0) symbols.push({ nonterminal: 'statements' });
    if (part) symbols.push({ terminal: part });
  });
  if (!symbols.some((s) => s.nonterminal)) throw new FieldError('use-locks', 'Every block is locked, so evolution has nothing to fill in: unlock a block or leave a branch empty.');
  // The locked program is the new start rule, in place of the toolbox grammar's.
  const rules = Object.fromEntries(Object.entries(toolboxObject.rules).filter(([name]) => name !== toolboxObject.start));
  return grammarToBnf(grammarFromObject({ start: 'locked', rules: { locked: [symbols], ...rules } }, { source: 'locked blocks' }));
}

// ------------------------------------------------------------------ in the Blockly workspace

/** A block and the blocks inside its inputs (not the blocks after it: those are separate statements). */
function blockAndInside(block) {
  const out = [block];
  for (const input of block.inputList) {
    for (let child = input.connection && input.connection.targetBlock(); child; child = child.getNextBlock()) out.push(...blockAndInside(child));
  }
  return out;
}

/** Marks (or unmarks) a block and every block inside it; locked blocks cannot be moved or deleted. */
function setLocked(block, lock) {
  for (const b of blockAndInside(block)) {
    b.data = lock ? LOCK_MARK : null;
    b.setMovable(!lock);
    b.setDeletable(!lock);
    showMark(b);
  }
}

function showMark(block) {
  const svg = block.getSvgRoot && block.getSvgRoot();
  if (svg) svg.classList.toggle('ev-locked', block.data === LOCK_MARK);
}

/**
 * Adds "Lock for evolution" / "Unlock" to every block's context menu, and keeps the marks
 * drawn after loads. Call once per workspace.
 */
function installLocking(Blockly, workspace, { t }) {
  const id = 'evobot_lock_for_evolution';
  if (!Blockly.ContextMenuRegistry.registry.getItem(id)) {
    Blockly.ContextMenuRegistry.registry.register({
      id,
      scopeType: Blockly.ContextMenuRegistry.ScopeType.BLOCK,
      weight: 60,
      displayText: (scope) => (scope.block.data === LOCK_MARK ? t('evUnlock') : t('evLock')),
      preconditionFn: (scope) => (scope.block.isShadow() ? 'hidden' : 'enabled'),
      callback: (scope) => {
        setLocked(scope.block, scope.block.data !== LOCK_MARK);
      },
    });
  }
  workspace.addChangeListener((event) => {
    if (event.type === Blockly.Events.FINISHED_LOADING || event.type === Blockly.Events.BLOCK_CREATE) {
      for (const block of workspace.getAllBlocks(false)) showMark(block);
    }
  });
}

module.exports = { lockedGrammarText, lockedBlockIds, countLocked, withHoles, setLocked, installLocking, LOCK_MARK };
