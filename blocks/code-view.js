'use strict';
// The text view beside the blocks: behaviour text ⇄ workspace JSON. The app calls
// textToWorkspace as the child types (a LangError with line and column means "keep the
// blocks as they are and show the message") and workspaceToText after each block edit.
const { parse, print } = require('../lang');
const { astToWorkspace, workspaceToAst } = require('./convert');

/**
 * Workspace JSON for behaviour text; throws the parser's LangError (line, col, expected).
 * `placeLike`: the workspace being replaced, whose stacks keep their places.
 */
function textToWorkspace(text, { source, placeLike } = {}) {
  return astToWorkspace(parse(text, { source }), { placeLike });
}

/** The canonical behaviour text of a workspace; throws a BlocksError naming the block. */
function workspaceToText(workspace) {
  return print(workspaceToAst(workspace));
}

/**
 * For live typing: {workspace} when the text parses, else {error: {message, line, col}}
 * (never throws for the child's text, so the editor can keep the last good blocks).
 */
function tryTextToWorkspace(text, { source, placeLike } = {}) {
  try {
    return { workspace: textToWorkspace(text, { source, placeLike }) };
  } catch (err) {
    if (!err.userFacing) throw err;
    return { error: { message: err.message, line: err.line, col: err.col } };
  }
}

module.exports = { textToWorkspace, workspaceToText, tryTextToWorkspace };
