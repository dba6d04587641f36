'use strict';
// Choosing the arena (picker with thumbnails), importing and exporting arena files, and
// saving the arena view as a PNG picture.
const { getArena, parseArenaText } = require('../../sim/arenas');
const { downloadBlob, readPickedFile } = require('./download');
const { editArena } = require('./arena-editor');
const { builtInArenaTitle } = require('./arena-titles');

function createArenaActions({ doc, dialogs, t, language, toast, builtIn, currentArena, elements, renderThumbnail, onArenaChanged, arenaView, titleOf }) {
  /** What the child sees an arena called: a built-in's title in the UI language, a custom arena's own. */
  function shownTitle(arena) {
    return arena === doc.project.arena.custom ? arena.title || arena.name : builtInArenaTitle(arena, language());
  }

  function drawThumb(canvas, arena) {
    const ctx = canvas.getContext('2d');
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    renderThumbnail(ctx, arena, { size: canvas.width });
  }

  function showCurrent() {
    const arena = currentArena();
    elements.title.textContent = shownTitle(arena);
    drawThumb(elements.thumb, arena);
  }

  function choose(name, custom = null) {
    doc.project = { ...doc.project, arena: { name, custom } };
    showCurrent();
    onArenaChanged();
  }

  async function pick() {
    const custom = doc.project.arena.custom;
    const tiles = builtIn.map((entry) => ({
      label: builtInArenaTitle(entry, language()),
      value: { name: entry.name, custom: null },
      pressed: !custom && doc.project.arena.name === entry.name,
      draw: (canvas) => drawThumb(canvas, getArena(entry.name)),
    }));
    if (custom) {
      tiles.push({ label: custom.title || custom.name, value: { name: custom.name, custom }, pressed: true, draw: (canvas) => drawThumb(canvas, custom) });
    }
    const chosen = await dialogs.pickTile(t('arenaTitle'), tiles);
    if (chosen) choose(chosen.name, chosen.custom);
  }

  elements.file.addEventListener('change', async () => {
    const file = elements.file.files[0];
    if (!file) return;
    try {
      const arena = parseArenaText(await readPickedFile(file), file.name);
      choose(arena.name, arena);
      toast(t('arenaImported', { title: arena.title || arena.name }));
    } catch (err) {
      if (!err.userFacing) throw err;
      dialogs.tell(t('importArena'), err.message);
    } finally {
      elements.file.value = ''; // picking the same file again is a new import
    }
  });

  function importFile() {
    elements.file.click();
  }

  async function edit() {
    const arena = currentArena();
    if (arena.kind !== 'continuous') {
      dialogs.tell(t('editArena'), t('editorGridOnly'));
      return;
    }
    // The editor proposes "<title> (mine)": in the child's language for a built-in.
    const edited = await editArena({ dialogs, t, arena: { ...arena, title: shownTitle(arena) } });
    if (edited) choose(edited.name, edited);
  }

  function exportFile() {
    const arena = currentArena();
    const blob = new Blob([JSON.stringify(arena, null, 2) + '\n'], { type: 'application/json' });
    downloadBlob(document, blob, `${arena.name}.json`);
  }

  async function exportPng() {
    const blob = await arenaView.toBlob();
    const stem = `${titleOf()}-${currentArena().name}`.replace(/[^\p{L}\p{N}_-]+/gu, '-');
    downloadBlob(document, blob, `${stem}.png`);
    toast(t('exported'));
  }

  return { pick, showCurrent, importFile, exportFile, exportPng, edit };
}

module.exports = { createArenaActions };
