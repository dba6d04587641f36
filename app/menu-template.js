'use strict';
// The application menu as data: each item sends a command name to the renderer, which
// handles it exactly like the matching toolbar button. Its words follow the renderer's UI
// language (the renderer tells the host through app.language; main.js rebuilds the menu).

const WORDS = {
  en: {
    file: 'File', newProject: 'New Project', open: 'Open…', examples: 'Examples…', save: 'Save', saveAs: 'Save As…',
    exportPng: 'Save Arena Picture…', close: 'Close Window', quit: 'Quit',
    edit: 'Edit', undo: 'Undo', redo: 'Redo', cut: 'Cut', copy: 'Copy', paste: 'Paste', selectAll: 'Select All',
    run: 'Run', runPause: 'Run / Pause', step: 'Step', stop: 'Stop', reset: 'Reset',
    view: 'View', resetZoom: 'Actual Size', zoomIn: 'Zoom In', zoomOut: 'Zoom Out', fullScreen: 'Toggle Full Screen',
  },
  de: {
    file: 'Datei', newProject: 'Neues Projekt', open: 'Öffnen…', examples: 'Beispiele…', save: 'Speichern', saveAs: 'Speichern unter…',
    exportPng: 'Bild der Arena speichern…', close: 'Fenster schließen', quit: 'Beenden',
    edit: 'Bearbeiten', undo: 'Rückgängig', redo: 'Wiederholen', cut: 'Ausschneiden', copy: 'Kopieren', paste: 'Einfügen', selectAll: 'Alles auswählen',
    run: 'Ausführen', runPause: 'Ausführen / Pause', step: 'Schritt', stop: 'Stopp', reset: 'Zurücksetzen',
    view: 'Ansicht', resetZoom: 'Originalgröße', zoomIn: 'Vergrößern', zoomOut: 'Verkleinern', fullScreen: 'Vollbild ein/aus',
  },
  fr: {
    file: 'Fichier', newProject: 'Nouveau projet', open: 'Ouvrir…', examples: 'Exemples…', save: 'Enregistrer', saveAs: 'Enregistrer sous…',
    exportPng: 'Enregistrer l’image de l’arène…', close: 'Fermer la fenêtre', quit: 'Quitter',
    edit: 'Édition', undo: 'Annuler', redo: 'Rétablir', cut: 'Couper', copy: 'Copier', paste: 'Coller', selectAll: 'Tout sélectionner',
    run: 'Exécution', runPause: 'Lancer / Pause', step: 'Pas à pas', stop: 'Arrêter', reset: 'Réinitialiser',
    view: 'Affichage', resetZoom: 'Taille réelle', zoomIn: 'Zoom avant', zoomOut: 'Zoom arrière', fullScreen: 'Plein écran',
  },
};
const MENU_LANGUAGES = Object.keys(WORDS);

/**
 * @param {(command: string) => void} send  @param {string} platform
 * @param {string} [language] the UI language; one the menu does not know is English
 */
function menuTemplate(send, platform, language = 'en') {
  const w = WORDS[language] || WORDS.en;
  const item = (label, command, accelerator) => ({ label, accelerator, click: () => send(command) });
  // Electron words its roles in English only: each role gets its label in the UI language.
  const role = (name, label) => ({ role: name, label });
  return [
    ...(platform === 'darwin' ? [{ role: 'appMenu' }] : []),
    {
      label: w.file,
      submenu: [
        item(w.newProject, 'new', 'CmdOrCtrl+N'),
        item(w.open, 'open', 'CmdOrCtrl+O'),
        item(w.examples, 'examples', 'CmdOrCtrl+Shift+E'),
        { type: 'separator' },
        item(w.save, 'save', 'CmdOrCtrl+S'),
        item(w.saveAs, 'save-as', 'CmdOrCtrl+Shift+S'),
        item(w.exportPng, 'export-png', 'CmdOrCtrl+P'),
        { type: 'separator' },
        platform === 'darwin' ? role('close', w.close) : role('quit', w.quit),
      ],
    },
    {
      label: w.edit,
      submenu: [role('undo', w.undo), role('redo', w.redo), { type: 'separator' }, role('cut', w.cut), role('copy', w.copy), role('paste', w.paste), role('selectAll', w.selectAll)],
    },
    {
      label: w.run,
      submenu: [
        item(w.runPause, 'run', 'F5'),
        item(w.step, 'step', 'F10'),
        item(w.stop, 'stop', 'Shift+F5'),
        item(w.reset, 'reset', 'CmdOrCtrl+R'),
      ],
    },
    {
      label: w.view,
      submenu: [role('resetZoom', w.resetZoom), role('zoomIn', w.zoomIn), role('zoomOut', w.zoomOut), { type: 'separator' }, role('togglefullscreen', w.fullScreen)],
    },
  ];
}

module.exports = { menuTemplate, MENU_LANGUAGES, MENU_WORDS: WORDS };
