'use strict';
// The search box over the blocks: typing filters the toolbox to the matching blocks; Enter (or
// the find button) selects, focuses and scrolls to the next matching block on the workspace,
// Shift+Enter to the previous one; Escape clears the box and puts the whole toolbox back.
// Ctrl+F (Cmd+F) brings the keyboard back to the box, so Ctrl+F, Enter finds the next block.

/**
 * @param {{input: HTMLInputElement, findButton: HTMLButtonElement, status: HTMLElement,
 *   editor: {filterToolbox(query: string): void, findInWorkspace(query: string, index: number): string[]},
 *   t: (key: string, vars?: Object) => string}} options
 */
function createBlockSearch({ input, findButton, status, editor, t }) {
  // Where the last find landed, so the next one moves on; a changed query starts again.
  let found = null; // {query, index, total}

  const query = () => input.value.trim();

  function showStatus() {
    if (!found) status.textContent = '';
    else if (found.total === 0) status.textContent = t('searchNoBlock', { query: found.query });
    else status.textContent = t('searchFound', { n: found.index + 1, total: found.total });
  }

  function find(step) {
    const text = query();
    if (!text) return;
    const index = found && found.query === text && found.total ? found.index + step : 0;
    const ids = editor.findInWorkspace(text, index);
    found = { query: text, index: ids.length ? ((index % ids.length) + ids.length) % ids.length : 0, total: ids.length };
    // Blockly focuses the block it selects, so the keyboard can work on it at once.
    showStatus();
  }

  function clear() {
    input.value = '';
    found = null;
    showStatus();
    editor.filterToolbox('');
  }

  input.addEventListener('input', () => {
    found = null;
    showStatus();
    editor.filterToolbox(query());
  });
  input.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') {
      event.preventDefault();
      find(event.shiftKey ? -1 : 1);
    } else if (event.key === 'Escape' && input.value) {
      event.preventDefault();
      clear();
    }
  });
  findButton.addEventListener('click', () => find(1));
  input.ownerDocument.addEventListener('keydown', (event) => {
    if (!(event.ctrlKey || event.metaKey) || event.shiftKey || event.altKey || event.key.toLowerCase() !== 'f') return;
    event.preventDefault();
    input.focus();
    input.select();
  });

  return {
    clear,
    /** The language changed: the placeholder and the status in the new words. */
    relabel() {
      input.placeholder = t('searchPlaceholder');
      showStatus();
    },
  };
}

module.exports = { createBlockSearch };
