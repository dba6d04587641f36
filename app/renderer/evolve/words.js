'use strict';
// The evolve panel's words in the app's three languages, kept here (not in app/renderer/msg)
// so the panel's words travel with the panel. Elements name them with data-ev-i18n (text) and
// data-ev-i18n-aria (aria-label); the language is the app's (i18n.language).
const { createPanelWords } = require('../panel-words');
const WORDS = {
  en: {
    evolve: 'Evolve', evTitle: 'Let evolution write a program', evModeEvolve: 'Evolve', evModeExplore: 'Explore',
    evClose: 'Back to my blocks', evGoal: 'What should the robot do?', evGoalReach: 'Reach the goal',
    evGoalInteresting: 'Do something interesting', evGoalFood: 'Eat the food', evArenas: 'Where?',
    evGrammar: 'Which blocks may evolution use?', evGrammarToolbox: 'Use the blocks in my toolbox', evGrammarFile: 'A grammar file…',
    evGrammarLocked: 'my locked blocks + my toolbox', evGrammarText: 'Grammar (for teachers, editable)',
    evHowLong: 'How long to search', evDurations: ['a quick look', 'a short while', 'a while', 'a long time', 'as long as the thesis'],
    evStartMine: 'Start from my program', evUseLocks: 'Keep my locked blocks, evolve the rest',
    evSamples: 'How many programs', evAngles: 'Try random turn angles of my program', evExpert: 'Expert settings',
    evGo: 'Evolve!', evExploreGo: 'Explore!', evStop: 'Stop and keep', evIdle: 'Pick a goal and press Evolve!',
    evStarting: 'Getting ready…', evStopping: 'Stopping after this generation…', evBest: 'best', evMean: 'mean',
    evProgress: 'Generation {generation} of run {run} · best {best} · about {left} s left',
    evExploreProgress: '{done} of {samples} programs · best {best} · about {left} s left',
    evFinished: 'Done! {n} different behaviours in the gallery.', evStopped: 'Stopped. {n} different behaviours kept in the gallery.',
    evGenerations: 'generations', evBestSoFar: 'Best so far: {name} {score}', evWatching: 'Watching: {name} {score}',
    evGalleryTitle: 'Gallery', evGalleryCount: '{n} behaviours, best first',
    evGalleryRestored: 'The gallery of the last search, saved with the project.', evLeast: 'Least interesting',
    evExportSheet: 'Save gallery picture', evExportJson: 'Save gallery (JSON)', evExportRun: 'Save the whole run',
    evWatch: 'Watch', evOpen: 'Open as blocks', evCompare: 'Compare', evCompareTitle: 'Side by side',
    evComparePickAnother: 'Pick one more behaviour to compare', evScoreMaze: 'fitness', evScoreCodelength: 'codelength', evScoreFood: 'food',
    evNeedProgram: 'Build a program with blocks first.', evFoundAt: ', run {run}, generation {generation}',
    evComment: 'Found by evolution: {goal}, grammar "{grammar}"{found}, {name} {score}.',
    evLock: 'Lock for evolution', evUnlock: 'Unlock for evolution',
    evHint: 'Press Evolve to let evolution write programs for you, or Connect to play them on a LEGO NXT.',
    evReachTip: 'Mazes are hard to solve by chance: build part of a way out, lock it (right-click a block), leave a branch empty and let evolution fill it in.',
    evGrammarTextName: 'Grammar text', evProgressName: 'Progress', evChartName: 'Best and mean fitness per generation',
    evReplayName: 'The behaviour replaying in the arena', evHistogramName: 'Histogram of the scores',
    evExpertRuns: 'Runs', evExpertGenerations: 'Generations', evExpertPopulation: 'Population', evExpertGenerationGap: 'Generation gap',
    evExpertCrossover: 'Crossover', evExpertMutation: 'Mutation', evExpertCodonSize: 'Codon size', evExpertMinCodon: 'Min codon',
    evExpertMaxCodon: 'Max codon', evExpertMaxWraps: 'Max wraps', evExpertSteps: 'Max steps', evExpertSeed: 'Seed', evExpertWorkers: 'Workers',
    evErrPickGoal: 'Pick what the robot should do.', evErrPickArena: 'Pick at least one arena.',
    evErrWholeNumber: '{label}: type a whole number (not “{text}”).', evErrNumber: '{label}: type a number (not “{text}”).',
    evErrWholeNumberRange: '{label}: type a whole number from {lo} to {hi} (not {value}).',
    evErrNumberRange: '{label}: type a number from {lo} to {hi} (not {value}).',
    evErrNumberAbove: '{label}: type a number above {lo}, up to {hi} (not {value}).',
  },
  de: {
    evolve: 'Evolution', evTitle: 'Lass die Evolution ein Programm schreiben', evModeEvolve: 'Evolution', evModeExplore: 'Erkunden',
    evClose: 'Zurück zu meinen Blöcken', evGoal: 'Was soll der Roboter tun?', evGoalReach: 'Das Ziel erreichen',
    evGoalInteresting: 'Etwas Interessantes tun', evGoalFood: 'Das Futter fressen', evArenas: 'Wo?',
    evGrammar: 'Welche Blöcke darf die Evolution nehmen?', evGrammarToolbox: 'Die Blöcke aus meinem Werkzeugkasten', evGrammarFile: 'Eine Grammatik-Datei…',
    evGrammarLocked: 'meine gesperrten Blöcke + mein Werkzeugkasten', evGrammarText: 'Grammatik (für Lehrkräfte, änderbar)',
    evHowLong: 'Wie lange suchen', evDurations: ['kurz reinschauen', 'ein Weilchen', 'eine Weile', 'lange', 'so lange wie in der Doktorarbeit'],
    evStartMine: 'Mit meinem Programm anfangen', evUseLocks: 'Gesperrte Blöcke behalten, den Rest entwickeln',
    evSamples: 'Wie viele Programme', evAngles: 'Zufällige Drehwinkel meines Programms probieren', evExpert: 'Einstellungen für Profis',
    evGo: 'Los!', evExploreGo: 'Erkunden!', evStop: 'Anhalten und behalten', evIdle: 'Wähle ein Ziel und drücke Los!',
    evStarting: 'Einen Moment…', evStopping: 'Hält nach dieser Generation an…', evBest: 'beste', evMean: 'Mittel',
    evProgress: 'Generation {generation} von Lauf {run} · beste {best} · noch etwa {left} s',
    evExploreProgress: '{done} von {samples} Programmen · beste {best} · noch etwa {left} s',
    evFinished: 'Fertig! {n} verschiedene Verhalten in der Galerie.', evStopped: 'Angehalten. {n} verschiedene Verhalten in der Galerie.',
    evGenerations: 'Generationen', evBestSoFar: 'Bisher am besten: {name} {score}', evWatching: 'Du siehst: {name} {score}',
    evGalleryTitle: 'Galerie', evGalleryCount: '{n} Verhalten, das beste zuerst',
    evGalleryRestored: 'Die Galerie der letzten Suche, mit dem Projekt gespeichert.', evLeast: 'Am wenigsten interessant',
    evExportSheet: 'Galerie als Bild speichern', evExportJson: 'Galerie speichern (JSON)', evExportRun: 'Den ganzen Lauf speichern',
    evWatch: 'Ansehen', evOpen: 'Als Blöcke öffnen', evCompare: 'Vergleichen', evCompareTitle: 'Nebeneinander',
    evComparePickAnother: 'Wähle noch ein Verhalten zum Vergleichen', evScoreMaze: 'Fitness', evScoreCodelength: 'Codelänge', evScoreFood: 'Futter',
    evNeedProgram: 'Baue zuerst ein Programm aus Blöcken.', evFoundAt: ', Lauf {run}, Generation {generation}',
    evComment: 'Von der Evolution gefunden: {goal}, Grammatik „{grammar}“{found}, {name} {score}.',
    evLock: 'Für die Evolution sperren', evUnlock: 'Für die Evolution freigeben',
    evHint: 'Drücke Evolution, dann schreibt die Evolution Programme für dich, oder Verbinden, um sie auf einem LEGO-NXT zu spielen.',
    evReachTip: 'Labyrinthe löst der Zufall kaum: Baue einen Teil des Wegs, sperre ihn (Rechtsklick auf einen Block), lass einen Zweig leer und die Evolution füllt ihn.',
    evGrammarTextName: 'Grammatiktext', evProgressName: 'Fortschritt', evChartName: 'Beste und mittlere Fitness pro Generation',
    evReplayName: 'Das Verhalten läuft in der Arena noch einmal ab', evHistogramName: 'Histogramm der Punktzahlen',
    evExpertRuns: 'Läufe', evExpertGenerations: 'Generationen', evExpertPopulation: 'Population', evExpertGenerationGap: 'Generationslücke',
    evExpertCrossover: 'Kreuzung', evExpertMutation: 'Mutation', evExpertCodonSize: 'Codon-Größe', evExpertMinCodon: 'Kleinstes Codon',
    evExpertMaxCodon: 'Größtes Codon', evExpertMaxWraps: 'Max. Umläufe', evExpertSteps: 'Max. Schritte', evExpertSeed: 'Startwert', evExpertWorkers: 'Helfer-Threads',
    evErrPickGoal: 'Wähle, was der Roboter tun soll.', evErrPickArena: 'Wähle mindestens eine Arena.',
    evErrWholeNumber: '{label}: Gib eine ganze Zahl ein (nicht „{text}“).', evErrNumber: '{label}: Gib eine Zahl ein (nicht „{text}“).',
    evErrWholeNumberRange: '{label}: Gib eine ganze Zahl von {lo} bis {hi} ein (nicht {value}).',
    evErrNumberRange: '{label}: Gib eine Zahl von {lo} bis {hi} ein (nicht {value}).',
    evErrNumberAbove: '{label}: Gib eine Zahl über {lo} und höchstens {hi} ein (nicht {value}).',
  },
  fr: {
    evolve: 'Évoluer', evTitle: "Laisse l'évolution écrire un programme", evModeEvolve: 'Évoluer', evModeExplore: 'Explorer',
    evClose: 'Retour à mes blocs', evGoal: 'Que doit faire le robot ?', evGoalReach: 'Atteindre le but',
    evGoalInteresting: 'Faire quelque chose d’intéressant', evGoalFood: 'Manger la nourriture', evArenas: 'Où ?',
    evGrammar: "Quels blocs l'évolution peut-elle utiliser ?", evGrammarToolbox: 'Les blocs de ma boîte à outils', evGrammarFile: 'Un fichier de grammaire…',
    evGrammarLocked: 'mes blocs verrouillés + ma boîte à outils', evGrammarText: 'Grammaire (pour les enseignants, modifiable)',
    evHowLong: 'Combien de temps chercher', evDurations: ['un coup d’œil', 'un petit moment', 'un moment', 'longtemps', 'aussi longtemps que la thèse'],
    evStartMine: 'Partir de mon programme', evUseLocks: 'Garder mes blocs verrouillés, faire évoluer le reste',
    evSamples: 'Combien de programmes', evAngles: 'Essayer des angles au hasard dans mon programme', evExpert: 'Réglages experts',
    evGo: 'Évoluer !', evExploreGo: 'Explorer !', evStop: 'Arrêter et garder', evIdle: 'Choisis un but et appuie sur Évoluer !',
    evStarting: 'Préparation…', evStopping: "Arrêt après cette génération…", evBest: 'meilleur', evMean: 'moyenne',
    evProgress: 'Génération {generation} du tour {run} · meilleur {best} · encore environ {left} s',
    evExploreProgress: '{done} sur {samples} programmes · meilleur {best} · encore environ {left} s',
    evFinished: 'Fini ! {n} comportements différents dans la galerie.', evStopped: 'Arrêté. {n} comportements différents gardés dans la galerie.',
    evGenerations: 'générations', evBestSoFar: 'Le meilleur pour l’instant : {name} {score}', evWatching: 'Tu regardes : {name} {score}',
    evGalleryTitle: 'Galerie', evGalleryCount: '{n} comportements, le meilleur d’abord',
    evGalleryRestored: 'La galerie de la dernière recherche, enregistrée avec le projet.', evLeast: 'Les moins intéressants',
    evExportSheet: 'Enregistrer l’image de la galerie', evExportJson: 'Enregistrer la galerie (JSON)', evExportRun: 'Enregistrer toute la recherche',
    evWatch: 'Regarder', evOpen: 'Ouvrir en blocs', evCompare: 'Comparer', evCompareTitle: 'Côte à côte',
    evComparePickAnother: 'Choisis encore un comportement à comparer', evScoreMaze: 'fitness', evScoreCodelength: 'longueur de code', evScoreFood: 'nourriture',
    evNeedProgram: "Construis d'abord un programme avec des blocs.", evFoundAt: ', tour {run}, génération {generation}',
    evComment: "Trouvé par l'évolution : {goal}, grammaire « {grammar} »{found}, {name} {score}.",
    evLock: "Verrouiller pour l'évolution", evUnlock: "Déverrouiller pour l'évolution",
    evHint: "Appuie sur Évoluer : l'évolution écrit des programmes pour toi, ou sur Connecter pour les jouer sur un LEGO NXT.",
    evReachTip: "Le hasard résout rarement un labyrinthe : construis une partie du chemin, verrouille-la (clic droit sur un bloc), laisse une branche vide et l'évolution la remplira.",
    evGrammarTextName: 'Texte de la grammaire', evProgressName: 'Progression', evChartName: 'Meilleure fitness et fitness moyenne par génération',
    evReplayName: 'Le comportement rejoué dans l’arène', evHistogramName: 'Histogramme des scores',
    evExpertRuns: 'Tours', evExpertGenerations: 'Générations', evExpertPopulation: 'Population', evExpertGenerationGap: 'Écart de génération',
    evExpertCrossover: 'Croisement', evExpertMutation: 'Mutation', evExpertCodonSize: 'Taille des codons', evExpertMinCodon: 'Codon minimal',
    evExpertMaxCodon: 'Codon maximal', evExpertMaxWraps: 'Enroulements max.', evExpertSteps: 'Pas max.', evExpertSeed: 'Graine', evExpertWorkers: 'Fils de calcul',
    evErrPickGoal: 'Choisis ce que le robot doit faire.', evErrPickArena: 'Choisis au moins une arène.',
    evErrWholeNumber: '{label} : tape un nombre entier (pas « {text} »).', evErrNumber: '{label} : tape un nombre (pas « {text} »).',
    evErrWholeNumberRange: '{label} : tape un nombre entier de {lo} à {hi} (pas {value}).',
    evErrNumberRange: '{label} : tape un nombre de {lo} à {hi} (pas {value}).',
    evErrNumberAbove: '{label} : tape un nombre au-dessus de {lo}, jusqu’à {hi} (pas {value}).',
  },
};

// The grammar picker's names for the grammars shipped in grammars/ (the project stores the file
// stem): a title and a one-line description each, per language.
const GRAMMARS = {
  en: {
    maze: ['Maze solving (thesis chapter 4)', 'Turn when a wall is ahead, otherwise move: listing 4.1 of the thesis.'],
    'colours-initial': ['Colour sensing (thesis first grammar)', 'A colour the robot sees makes it turn, never move: listing 5.1 of the thesis.'],
    'colours-example1': ['Colour sensing (thesis example 1)', 'Right turns for white, yellow and blue, left turns for green and red: listing 5.4 of the thesis.'],
    'colours-example2': ['Colour sensing (thesis example 2)', 'Any colour may lead to a left or right turn of 5 to 90 degrees: listing 5.6 of the thesis.'],
    'santa-fe': ['Santa Fe ant trail', 'The classic grammar for the ant that follows a trail of food.'],
    'grid-maze': ['Grid mazes (Hampton Court, Chevening House)', 'Wall following on grid worlds: a wall ahead may lead to a short sequence of moves.'],
    'all-blocks': ['All the blocks', 'Every block of the language, for open-ended search.'],
  },
  de: {
    maze: ['Labyrinthe lösen (Doktorarbeit, Kapitel 4)', 'Vor einer Wand drehen, sonst fahren: Listing 4.1 der Doktorarbeit.'],
    'colours-initial': ['Farben erkennen (erste Grammatik der Doktorarbeit)', 'Eine Farbe, die der Roboter sieht, lässt ihn drehen, nie fahren: Listing 5.1 der Doktorarbeit.'],
    'colours-example1': ['Farben erkennen (Beispiel 1 der Doktorarbeit)', 'Rechts drehen bei Weiß, Gelb und Blau, links bei Grün und Rot: Listing 5.4 der Doktorarbeit.'],
    'colours-example2': ['Farben erkennen (Beispiel 2 der Doktorarbeit)', 'Jede Farbe kann zu einer Links- oder Rechtsdrehung um 5 bis 90 Grad führen: Listing 5.6 der Doktorarbeit.'],
    'santa-fe': ['Santa-Fe-Ameisenpfad', 'Die klassische Grammatik für die Ameise, die einer Futterspur folgt.'],
    'grid-maze': ['Gitter-Labyrinthe (Hampton Court, Chevening House)', 'An der Wand entlang in Gitterwelten: Eine Wand vorne kann zu einer kurzen Folge von Zügen führen.'],
    'all-blocks': ['Alle Blöcke', 'Jeder Block der Sprache, für eine offene Suche.'],
  },
  fr: {
    maze: ['Résoudre un labyrinthe (thèse, chapitre 4)', 'Tourner devant un mur, sinon avancer : listing 4.1 de la thèse.'],
    'colours-initial': ['Détecter les couleurs (première grammaire de la thèse)', 'Une couleur que voit le robot le fait tourner, jamais avancer : listing 5.1 de la thèse.'],
    'colours-example1': ['Détecter les couleurs (exemple 1 de la thèse)', 'Virages à droite pour le blanc, le jaune et le bleu, à gauche pour le vert et le rouge : listing 5.4 de la thèse.'],
    'colours-example2': ['Détecter les couleurs (exemple 2 de la thèse)', 'Toute couleur peut mener à un virage à gauche ou à droite de 5 à 90 degrés : listing 5.6 de la thèse.'],
    'santa-fe': ['Piste de la fourmi de Santa Fe', 'La grammaire classique de la fourmi qui suit une piste de nourriture.'],
    'grid-maze': ['Labyrinthes en grille (Hampton Court, Chevening House)', 'Longer les murs dans des mondes en grille : un mur devant peut mener à une courte suite de mouvements.'],
    'all-blocks': ['Tous les blocs', 'Chaque bloc du langage, pour une recherche ouverte.'],
  },
};
const grammarTitleKey = (stem) => `evGrammarTitle:${stem}`;
const grammarAboutKey = (stem) => `evGrammarAbout:${stem}`;
/** A shipped grammar's title and description in t's language; a grammar without words shows its stem. */
function grammarWords(stem, t) {
  return stem in GRAMMARS.en ? { title: t(grammarTitleKey(stem)), about: t(grammarAboutKey(stem)) } : { title: stem, about: '' };
}
for (const [language, grammars] of Object.entries(GRAMMARS)) {
  for (const [stem, [title, about]] of Object.entries(grammars)) {
    WORDS[language][grammarTitleKey(stem)] = title;
    WORDS[language][grammarAboutKey(stem)] = about;
  }
}

// Each expert field's label is the word evExpert<Field> (e.g. evExpertRuns for 'runs').
const expertLabelKey = (field) => `evExpert${field[0].toUpperCase()}${field.slice(1)}`;
// The label a form message names its field by: an expert field's, or the explore box's.
const fieldLabelKey = (field) => (field === 'samples' ? 'evSamples' : expertLabelKey(field));

/** @param {{language: string}} i18n the app's i18n (its language is followed live) */
function createEvolveWords(i18n) {
  return createPanelWords(WORDS, i18n, 'ev');
}

/**
 * A settings.js FieldError as the form says it next to its field: its word in t's language,
 * naming the field by its label; English as settings.js wrote it when the form has no word for it.
 * @param {FieldError} err  @param {(key: string, vars?: Object) => string} t the panel's words
 */
function formErrorText(err, t) {
  if (!err.word || !(err.word.key in WORDS.en)) return err.message;
  const label = err.field && fieldLabelKey(err.field) in WORDS.en ? t(fieldLabelKey(err.field)) : '';
  return t(err.word.key, { ...err.word.vars, label });
}

module.exports = { createEvolveWords, formErrorText, expertLabelKey, grammarWords, WORDS };
