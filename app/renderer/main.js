'use strict';
// The renderer's entry: builds the IDE from its parts and wires them together.
// Blocks ⇄ AST ⇄ text; AST + arena → simulator messages → replay → canvas and counters;
// the project document ⇄ host (files, autosave).
const Blockly = require('blockly');
require('./styles-as-links').styleElementsAsLinks(); // before Blockly writes its CSS: the CSP allows no inline styles
const { listArenas, getArena } = require('../../sim/arenas');
const { renderThumbnail } = require('../../sim/draw');
const { makeProfile } = require('../../sim/profile');
const { parse, print } = require('../../lang');
const { nameColourNumbers } = require('../../lang/colours');
const { BlocksError, explainProblem } = require('../../blocks');
const { createHostClient } = require('./host-client');
const { createI18n } = require('./i18n');
const { loadPreferences, savePreferences } = require('./preferences');
const { createContrastSwitch } = require('./contrast');
const { createBlockSearch } = require('./search-box');
const { createEditor } = require('./editor');
const { renameWorkspaceChrome } = require('./blockly-chrome');
const { installKeyboardDrop } = require('./keyboard-drop');
const { installZoomButtons } = require('./zoom-buttons');
const { installUndoButtons } = require('./undo-buttons');
const { createProjectUndo } = require('./project-undo');
const { createCodeView, parseErrorText } = require('./code-view');
const { createNxcView } = require('./nxc-view');
const { downloadBlob } = require('./download');
const { createArenaView } = require('./arena-view');
const { createRunControls } = require('./run-controls');
const { SPEEDS } = require('./player');
const { createSimChannel } = require('./sim-channel');
const { counterRows, renderCounters } = require('./counters');
const { setText, setProperty } = require('./dom-writes');
const { createDialogs } = require('./dialogs');
const { createProjectSession } = require('./project-session');
const { newProject } = require('./project-format');
const { createFileActions } = require('./file-actions');
const { createArenaActions } = require('./arena-actions');
const { builtInArenaTitle } = require('./arena-titles');
const { mountEvolvePanel } = require('./evolve/mount');
const { mountRobotPanel } = require('./robot/mount');
const { mountLessons } = require('./lessons/mount');
const { createChallenges } = require('./lessons/challenges');
const { blockLabel } = require('./lessons/block-label');
const { mountRobots } = require('./robots/mount');
const { frameAt } = require('./robots/race');
const { teamStarts } = require('../../evolver/fitness');

const $ = (id) => document.getElementById(id);

function startApp() {
  const preferences = loadPreferences(localStorage, window.matchMedia && ((query) => window.matchMedia(query)), navigator.languages);
  const i18n = createI18n(preferences.language);
  const t = i18n.t;
  const host = createHostClient(window);
  const dialogs = createDialogs($('dialog'), t);
  const builtIn = listArenas();

  // The document being edited, apart from the blocks (which live in the editor).
  const doc = { project: newProject({ title: t('untitled'), arena: 'colour' }) };
  const currentArena = () => doc.project.arena.custom || getArena(doc.project.arena.name);
  let lessons = null; // the lesson panel (app/renderer/lessons/), made once the editor exists
  // While the app named the document (Untitled, an example's, a lesson's or evolution's name) and
  // no file holds it yet, its title follows the UI language: this says it in the language of the moment.
  let appTitle = () => t('untitled');

  function toast(message, isError = false) {
    const box = $('toast');
    box.textContent = message;
    box.classList.toggle('error', isError);
    box.hidden = false;
    clearTimeout(toast.timer);
    toast.timer = setTimeout(() => { box.hidden = true; }, isError ? 7000 : 3500);
  }

  const session = createProjectSession({ host, onState: showDocumentState });
  function showDocumentState(state) {
    $('project-name').textContent = doc.project.title;
    $('dirty-mark').hidden = !state.dirty;
    $('save-state').textContent = state.dirty ? (state.autosaved ? t('autosaved') : '') : (state.fileName ? t('saved') : t('unsaved'));
    document.title = `${state.dirty ? '● ' : ''}${doc.project.title} – Evobot Studio`;
  }

  const arenaStage = document.querySelector('.arena-stage');
  const arenaView = createArenaView({ canvas: $('arena-canvas'), stage: arenaStage, devicePixelRatio: window.devicePixelRatio || 1,
    maxHeight: () => arenaStage.clientHeight - 8, // the stage takes the room the controls leave (styles.css)
    legend: { canvas: $('arena-legend'), words: () => ({ visitsLog: t('legendVisitsLog'), visitsLinear: t('legendVisitsLinear'), none: t('legendNone') }) },
  });
  // Controls that wrap or a counter more change the stage's room without a window resize.
  if (typeof ResizeObserver === 'function') new ResizeObserver(() => arenaView.refit()).observe(arenaStage);
  const showFlags = () => ({
    trail: $('show-trail').checked, heatmap: $('show-heatmap').checked,
    sensors: $('show-sensors').checked, legend: $('show-legend').checked,
  });

  // While a replay plays at one step a frame or faster, the running block's highlight moves on
  // every sixth frame (ten times a second at 60 fps): each move makes Blockly restyle and repaint
  // its workspace, which cost as much as the rest of the frame, and no child follows sixty a
  // second. Slower, paused, stepped or finished, it is the exact block.
  const HIGHLIGHT_EVERY_FRAMES = 6;
  let framesSinceHighlight = 0;
  function highlightRunning(player, nodeId) {
    const fast = player.state === 'playing' && SPEEDS[player.speed].framesPerTick >= 1;
    if (fast && ++framesSinceHighlight < HIGHLIGHT_EVERY_FRAMES) return;
    framesSinceHighlight = 0;
    editor.highlight(nodeId);
  }

  function renderArena(player) {
    const arena = currentArena();
    const team = robots.scene(player);
    arenaView.show({ arena, profile: makeProfile(doc.project.profile), show: showFlags(), replay: player, team });
    robots.renderRace(player);
    $('counters').hidden = Boolean(team);
    if (team) {
      renderTeamRun(player);
      return;
    }
    renderCounters($('counters'), counterRows(arena, player, t, editor.settings.level, i18n.language));
    const frame = player.frame;
    highlightRunning(player, frame && player.state !== 'finished' ? frame.nodeId : null);
    const message = $('arena-message');
    const goal = player.finished && player.episode.result.goalReached;
    setProperty(message, 'className', `arena-message${goal ? ' goal' : ''}`);
    setText(message, goal ? t('goalReachedMsg') : (player.finished ? t('finishedMsg', { steps: player.episode.result.steps }) : ''));
    // Each Run that reaches the end is one try for the lesson (a redraw of the end is not).
    if (player.finished && player.endings !== renderArena.endings && lessons) lessons.runFinished(lessonRun(player.episode.result));
    renderArena.endings = player.endings;
  }

  /** Several robots: the open tab's robot's running block lit; the race view says who leads. */
  function renderTeamRun(player) {
    const running = player.episode && player.episode.team;
    const frame = running && player.state !== 'finished' ? frameAt(player.episode.team[robots.team.selected] || player.episode.team[0], player.index) : null;
    highlightRunning(player, frame ? frame.nodeId : null);
    const message = $('arena-message');
    message.className = 'arena-message';
    message.textContent = running && player.finished ? t('finishedMsg', { steps: player.episode.result.steps }) : '';
  }

  /** A finished run as the lesson checks read it (lessons/checks.js). */
  function lessonRun(result, { onRobot = false } = {}) {
    return {
      result, program: completeProgram({ quiet: true }), onRobot, profile: doc.project.profile,
      arena: currentArena(), sensorOffsetCm: makeProfile(doc.project.profile).sensorOffsetCm, evolvedFrom: doc.project.evolvedFrom,
    };
  }

  function showRunError(text) {
    const message = $('arena-message');
    message.className = 'arena-message error';
    message.textContent = text;
  }

  const sim = createSimChannel({ createWorker: () => (typeof Worker === 'function' && location.protocol !== 'file:' ? new Worker('dist/sim-worker.js') : null) });
  const runControls = createRunControls({
    sim,
    buttons: { run: $('btn-run'), step: $('btn-step'), stop: $('btn-stop'), reset: $('btn-reset') },
    speedInput: $('speed-input'),
    speedLabel: $('speed-label'),
    t,
    request: () => {
      codeView.flush();
      // The text the child typed is the program they mean: never quietly run the older blocks instead.
      if (codeView.hasError) {
        showRunError(t('textErrorBlocksRun'));
        return null;
      }
      const program = completeProgram();
      if (!program) return null;
      if (program.body.length === 0 && program.procedures.length === 0) {
        showRunError(t('emptyProgram'));
        return null;
      }
      const setting = { arena: currentArena(), profile: doc.project.profile, seed: doc.project.run.seed, steps: doc.project.run.steps };
      if (!robots.active) return { program, ...setting };
      try {
        return { robots: robots.runRobots(program), ...setting };
      } catch (err) {
        if (!err.userFacing) throw err;
        showRunError(err.message);
        return null;
      }
    },
    onReplay: renderArena,
    // A program's own error (too deep a call) is said in the child's language, like a text error.
    onError: (err) => showRunError(err.code ? parseErrorText(err, t, editor.settings.level) : err.message),
  });

  // Everything that changes the program or the setting makes the shown run stale.
  function programChanged() {
    runControls.invalidate();
    session.edited(snapshot());
  }

  const editor = createEditor({
    Blockly,
    container: $('blocks'),
    onChange: () => {
      const ast = completeProgram({ quiet: true });
      if (ast) {
        codeView.showAst(ast);
        nxcView.show(ast);
      }
      programChanged();
    },
  });
  const codeView = createCodeView({
    textarea: $('code-text'),
    status: $('code-status'),
    t,
    level: () => editor.settings.level,
    onProgram: (ast) => {
      editor.loadTypedAst(ast);
      nxcView.show(editor.getAst());
      programChanged();
    },
  });
  const nxcView = createNxcView({
    pre: $('code-nxc'), profile: () => makeProfile(doc.project.profile), host, t, toast,
    save: (blob, fileName) => downloadBlob(document, blob, fileName),
    setting: () => ({ title: doc.project.title, steps: doc.project.run.steps, profile: doc.project.profile }),
  });
  // Several robots (app/renderer/robots/): the tabs over the blocks choose whose program they show.
  const robots = mountRobots({
    elements: {
      tabs: $('robot-tabs'), add: $('btn-add-robot'), details: $('robot-details'),
      race: $('race-view'), raceFirst: $('race-first'), raceExplorer: $('race-explorer'), raceTable: $('race-table'), heatmapOf: $('heatmap-of'),
    },
    i18n, currentArena, profile: () => doc.project.profile, toast,
    editing: editorProgram,
    // Another robot's program: Blockly's undo must not reach back into the one shown before.
    showProgram: (program) => {
      showProgram(program);
      editor.workspace.clearUndo();
    },
    edited: programChanged,
    redraw: () => renderArena(runControls.player),
    relayout: () => editor.resize(),
  });

  $('btn-save-nxc').addEventListener('click', () => nxcView.saveNxc());
  $('btn-save-rxe').addEventListener('click', () => nxcView.saveRxe());

  /**
   * The blocks' program, or null while a block is unfinished (an empty slot): then the text
   * view says which block, and (unless quiet, i.e. mid-edit) the arena says so too.
   */
  function completeProgram({ quiet = false } = {}) {
    try {
      return editor.getAst();
    } catch (err) {
      if (!(err instanceof BlocksError)) throw err;
      const message = explainProblem(err, i18n.language);
      codeView.showProblem(message);
      if (!quiet) {
        showRunError(message);
        editor.select(err.blockId);
      }
      return null;
    }
  }

  /** The program in the editor as a project stores it. */
  function editorProgram() {
    // An unfinished block leaves the text as it last was; the workspace keeps every block.
    const ast = completeProgram({ quiet: true });
    return { text: ast ? print(ast) : codeView.text, workspace: editor.saveJson() };
  }

  /** The project as it would be saved now. */
  function snapshot() {
    const project = { ...doc.project, ...robots.projectFields(), view: showFlags() };
    if (!robots.active) delete project.robots;
    return project;
  }

  /**
   * Shows a program in the blocks, the text and the NXC views. A program that comes as text only
   * (an example, a lesson's start) says its colours by name at the beginner level, as an evolved
   * one does: `colour-ahead? 55` is green's block, a shade a swatch and words (nameColourNumbers).
   */
  function showProgram(program, source) {
    if (program.workspace) editor.loadJson(program.workspace);
    else {
      const ast = parse(program.text, { source });
      editor.loadAst(editor.settings.level === 'expert' ? ast : nameColourNumbers(ast));
    }
    const ast = editor.getAst();
    codeView.showAst(ast);
    nxcView.show(ast);
  }

  /** Shows a project: its blocks, arena and settings. */
  function loadProject(project) {
    doc.project = project;
    showProgram(project.program, project.title);
    editor.workspace.clearUndo(); // another document: Undo must not reach back into the one before (asked about first)
    robots.load(project);
    $('steps-input').value = String(project.run.steps);
    $('seed-input').value = String(project.run.seed);
    for (const [key, value] of Object.entries(project.view)) $(`show-${key}`).checked = value;
    arenaActions.showCurrent();
    evolve.panel.showEvolution(project.evolution);
    runControls.invalidate();
    showDocumentState(session.state); // the title shown is the project's, also when the session changed first (recovery)
  }

  const arenaActions = createArenaActions({
    doc, dialogs, t, language: () => i18n.language, toast, builtIn, currentArena,
    elements: { title: $('arena-title'), thumb: $('arena-pick-thumb'), file: $('arena-file') },
    renderThumbnail,
    onArenaChanged: () => {
      robots.arenaChanged();
      programChanged();
    },
    arenaView,
    titleOf: () => doc.project.title,
  });

  const fileActions = createFileActions({
    host, session, dialogs, t, has: i18n.has, language: () => i18n.language, toast,
    snapshot, loadProject,
    setTitle: (title) => { doc.project = { ...doc.project, title }; },
    arenaNames: builtIn.map((a) => a.name),
    pickFile: () => $('project-file').click(),
    download: (blob, name) => downloadBlob(document, blob, name),
    // A new project keeps the built-in arena in use; an edited one belongs to its own project.
    blankProject: () => {
      appTitle = () => t('untitled');
      return newProject({ title: appTitle(), ...(doc.project.arena.custom ? {} : { arena: doc.project.arena.name }) });
    },
    titleFollowsLanguage: (words) => { appTitle = words; }, // an example's title
  });

  function readSetting(input, field, min, max) {
    const value = Number(input.value);
    const ok = input.value.trim() !== '' && Number.isInteger(value) && value >= min && value <= max;
    input.setAttribute('aria-invalid', String(!ok));
    if (!ok) {
      toast(t('badWholeNumber', { field: t(field === 'steps' ? 'maxSteps' : 'seed'), min, max }), true);
      return;
    }
    doc.project = { ...doc.project, run: { ...doc.project.run, [field]: value } };
    programChanged();
  }
  $('steps-input').addEventListener('change', () => readSetting($('steps-input'), 'steps', 1, 100000));
  $('seed-input').addEventListener('change', () => readSetting($('seed-input'), 'seed', 0, 2147483647));
  for (const key of ['trail', 'heatmap', 'sensors', 'legend']) {
    $(`show-${key}`).addEventListener('change', () => {
      renderArena(runControls.player);
      session.edited(snapshot());
    });
  }

  // Text and NXC tabs.
  for (const [tab, panel, other, otherPanel] of [['tab-text', 'code-text', 'tab-nxc', 'code-nxc'], ['tab-nxc', 'code-nxc', 'tab-text', 'code-text']]) {
    $(tab).addEventListener('click', () => {
      $(tab).setAttribute('aria-selected', 'true');
      $(other).setAttribute('aria-selected', 'false');
      $(panel).hidden = false;
      $(otherPanel).hidden = true;
      $('nxc-actions').hidden = panel !== 'code-nxc';
    });
  }

  const rememberPreferences = () => savePreferences(localStorage, {
    language: i18n.language, level: editor.settings.level, highContrast: editor.settings.highContrast,
  });
  // The host's own words (Electron's menu) follow the UI language too.
  const tellHostLanguage = () => host.call('app.language', { language: i18n.language }).catch((err) => toast(err.message, true));
  $('language-select').value = preferences.language;
  $('level-select').value = preferences.level;
  $('language-select').addEventListener('change', () => {
    const appNamed = appTitle(); // in the language being left
    i18n.setLanguage($('language-select').value);
    // A project the user never named ("Untitled", an example's, a lesson's) is named in the language of the moment.
    if (!session.state.fileName && doc.project.title === appNamed) doc.project = { ...doc.project, title: appTitle() };
    i18n.apply(document);
    editor.setLanguage(i18n.language);
    renameWorkspaceChrome(Blockly, editor.workspace);
    runControls.relabel();
    codeView.relabel();
    robots.relabel();
    renderArena(runControls.player);
    arenaActions.showCurrent();
    showDocumentState(session.state);
    rememberPreferences();
    tellHostLanguage();
  });
  $('level-select').addEventListener('change', () => {
    editor.setLevel($('level-select').value);
    renderArena(runControls.player); // the counters' words follow the level
    codeView.relabel(); // and a text error's (colour names only at beginner)
    rememberPreferences();
  });

  const commands = {
    new: fileActions.newProject,
    open: fileActions.open,
    save: fileActions.save,
    'save-as': fileActions.saveAs,
    examples: fileActions.examples,
    'export-png': arenaActions.exportPng,
    run: runControls.run,
    step: runControls.step,
    stop: runControls.stop,
    reset: runControls.reset,
  };
  $('btn-new').addEventListener('click', commands.new);
  $('btn-open').addEventListener('click', commands.open);
  $('btn-save').addEventListener('click', commands.save);
  $('btn-save-as').addEventListener('click', commands['save-as']);
  $('btn-examples').addEventListener('click', commands.examples);
  $('btn-export-png').addEventListener('click', commands['export-png']);
  $('btn-arena-pick').addEventListener('click', arenaActions.pick);
  $('btn-arena-edit').addEventListener('click', arenaActions.edit);
  $('btn-arena-import').addEventListener('click', arenaActions.importFile);
  $('btn-arena-export').addEventListener('click', arenaActions.exportFile);
  host.on('menu', (command) => commands[command] && commands[command]());
  // Projects from this computer: the Open dialog's file picker, or a .evobot file dropped on the window.
  $('project-file').addEventListener('change', () => {
    const file = $('project-file').files[0];
    $('project-file').value = ''; // the same file picked again opens again
    if (file) fileActions.openFile(file, { discardAsked: true }); // the picker is the Open dialog's, which asked
  });
  const droppedProject = (event) => [...((event.dataTransfer && event.dataTransfer.files) || [])].find((f) => /\.evobot$/i.test(f.name));
  window.addEventListener('dragover', (event) => {
    if (event.dataTransfer && [...event.dataTransfer.types].includes('Files')) event.preventDefault();
  });
  window.addEventListener('drop', (event) => {
    const file = droppedProject(event);
    if (!file) return;
    event.preventDefault();
    fileActions.openFile(file);
  });
  host.on('disconnected', () => toast(t('hostLost'), true));
  window.addEventListener('keydown', (event) => {
    if (!(event.ctrlKey || event.metaKey) || window.evobotHost) return; // Electron's menu has these
    const key = event.key.toLowerCase();
    const command = key === 's' ? (event.shiftKey ? 'save-as' : 'save') : key === 'o' ? 'open' : null;
    if (!command) return;
    event.preventDefault();
    commands[command]();
  });
  window.addEventListener('resize', () => {
    editor.resize();
    arenaView.refit();
  });

  i18n.apply(document);
  tellHostLanguage();
  editor.start({ language: preferences.language, level: preferences.level, highContrast: preferences.highContrast });
  installKeyboardDrop(Blockly, editor.workspace, { t, status: $('blocks-status') });
  installZoomButtons({ Blockly, workspace: editor.workspace, buttons: { zoomIn: $('btn-zoom-in'), zoomOut: $('btn-zoom-out'), reset: $('btn-zoom-reset') } });
  installUndoButtons({ workspace: editor.workspace, buttons: { undo: $('btn-undo'), redo: $('btn-redo') } });
  // Blockly's CSS comes as blob: style sheets (styles-as-links.js) that load after it measured its
  // toolbox, which it then took for the whole column: measure again as each one arrives.
  for (const link of document.querySelectorAll('link[rel="stylesheet"][href^="blob:"]')) link.addEventListener('load', () => editor.resize(), { once: true });
  createContrastSwitch({
    button: $('btn-contrast'), root: document.documentElement, initial: preferences.highContrast,
    onChange: (on) => {
      editor.setHighContrast(on);
      rememberPreferences();
    },
  });
  const blockSearch = createBlockSearch({ input: $('block-search'), findButton: $('btn-find-block'), status: $('block-search-status'), editor, t });
  blockSearch.relabel();
  $('language-select').addEventListener('change', () => blockSearch.relabel());

  // The evolve panel (app/renderer/evolve/): a program it opens as blocks runs with its arena and
  // settings, and the project remembers the evolved program (the lessons' `evolved` check reads it).
  // What "Open as blocks" changes besides the blocks, in the same undo step as them (project-undo.js).
  const openedFields = () => ({
    project: { title: doc.project.title, arena: doc.project.arena, run: doc.project.run, evolvedFrom: doc.project.evolvedFrom },
    appTitle, robots: snapshot().robots,
  });
  const projectUndo = createProjectUndo(Blockly, editor.workspace, {
    read: openedFields,
    apply: (fields) => {
      doc.project = { ...doc.project, ...fields.project };
      appTitle = fields.appTitle;
      robots.load({ robots: fields.robots });
      $('steps-input').value = String(doc.project.run.steps);
      $('seed-input').value = String(doc.project.run.seed);
      arenaActions.showCurrent();
      showDocumentState(session.state);
      programChanged();
    },
  });
  const evolve = mountEvolvePanel({
    Blockly, editor, i18n, button: $('btn-evolve'), container: document.querySelector('.workbench'),
    program: () => completeProgram({ quiet: true }),
    useRunSettings: (settings) => projectUndo.change(() => useRunSettings(settings)),
  });
  /** The setting an evolved program opens in (evolve/mount.js useRunSettings). */
  function useRunSettings({ arena, steps, seed, team = 1, evolvedFrom }) {
    doc.project = { ...doc.project, arena: { name: arena, custom: null }, run: { ...doc.project.run, steps, seed }, evolvedFrom };
    // A document with no file of its own (an example, a blank one) is now evolution's program, and
    // says so; a saved file (and an open lesson) keeps its name, marked as changed.
    if (!session.state.fileName && !(lessons && lessons.panel.view)) {
      appTitle = () => t('evolvedTitle', { arena: builtInArenaTitle(getArena(arena), i18n.language) });
      doc.project = { ...doc.project, title: appTitle() };
    }
    $('steps-input').value = String(steps);
    $('seed-input').value = String(seed);
    arenaActions.showCurrent();
    // An evolved team opens as that many copies, where its fitness ran them.
    if (team > 1) robots.useCopies(teamStarts(getArena(arena), team, seed));
    else robots.arenaChanged();
    programChanged();
  }
  evolve.relabel();
  $('language-select').addEventListener('change', () => evolve.relabel());
  $('level-select').addEventListener('change', () => evolve.relabel()); // the cards' words follow the level
  // Its settings are part of the project: a change is an edit like any other (unsaved, autosaved).
  evolve.panel.onEvolutionChange((evolution) => {
    doc.project = { ...doc.project, evolution };
    session.edited(snapshot());
  });

  loadProject(doc.project);
  const recovering = Promise.resolve(fileActions.recover());

  // The robot panel (app/renderer/robot/, docs/robot-panel.md): Connect opens it; Play on robot runs the workspace's program.
  const robot = mountRobotPanel({
    host, i18n, button: $('btn-connect'), container: document.querySelector('.workbench'), arenaCanvas: $('arena-canvas'),
    program: () => completeProgram({ quiet: true }),
    setting: () => ({ arena: currentArena(), profile: doc.project.profile, steps: doc.project.run.steps, seed: doc.project.run.seed, level: editor.settings.level }),
    saveProfile: (profile) => {
      doc.project = { ...doc.project, profile };
      programChanged();
    },
    onPlayed: (outcome, played) => lessons.runFinished({ ...lessonRun(outcome, { onRobot: !outcome.stopped }), program: played }),
    // Two NXTs at once: each robot's program (its tab) and start pose; null with one robot.
    teamRobots: () => {
      if (!robots.active) return null;
      const ast = completeProgram({ quiet: true });
      if (!ast) return { problem: t('rbNoProgram') };
      try {
        return robots.runRobots(ast);
      } catch (err) {
        if (!err.userFacing) throw err;
        return { problem: err.message };
      }
    },
  });
  $('language-select').addEventListener('change', () => robot.relabel());
  $('level-select').addEventListener('change', () => robot.showProfile()); // the calibration's words follow the level

  // Lessons and challenges (docs/lessons.md): the Lessons button, the step panel over the blocks, the welcome.
  const challenges = createChallenges({
    dialogs, i18n, toast, snapshot, program: () => completeProgram({ quiet: true }), level: () => editor.settings.level,
    openChallenge: () => (lessons.panel.view && lessons.panel.view.kind === 'challenge' ? lessons.panel.view.challenge : null),
    label: (word) => blockLabel(Blockly, word),
  });
  lessons = mountLessons({
    Blockly, i18n, dialogs, storage: localStorage, editor, button: $('btn-lessons'), container: $('blocks-region'), challenges,
    // A lesson's or challenge's project replaces the open one; unsaved work outside a lesson is asked about first.
    openProject: async (project) => {
      if (!lessons.panel.view && session.state.dirty && !(await dialogs.confirm(t('discardTitle'), t('discardText'), t('discardOk')))) return false;
      appTitle = () => lessons.openTitle();
      loadProject(project);
      session.replace(snapshot());
      return true;
    },
  });
  $('language-select').addEventListener('change', () => lessons.relabel());
  recovering.then((recovered) => lessons.started(recovered));

  // The Run button's simulator starts once the workspace is usable, so the first Run does not
  // wait for it and the page's load does not either; the other panels start theirs when used.
  (window.requestIdleCallback || ((fn) => setTimeout(fn, 200)))(() => sim.start(), { timeout: 2000 });
  // A handle for tests and for curious teachers in the developer console.
  window.evobotStudio = { Blockly, editor, runControls, session, snapshot, loadProject, doc, evolvePanel: evolve.panel, robotPanel: robot.panel, lessons, team: robots.team };
}

startApp();
