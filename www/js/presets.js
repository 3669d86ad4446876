// The paper's experiments, one click away: each preset sets the environment, the
// strategy, the view and the run length of one figure of Moulin-Frier & Oudeyer (2013),
// with the paper's parameters (the page's defaults), and says in two sentences what to
// look for. The URL names a preset as ?preset=fig2 (js/url.js); a preset holds only as
// long as the page's settings are still the preset's (presetOf).
//
// "Curiosity and the noisy TV" opens the panel of model babbling (js/babbling.js) on the
// tool-use environment instead of a run of the page's Lab: its note is NOISY_TV_NOTE below, the
// one place of its sentences; its figures are the study's of docs/tool-use.md. "Vocal
// development" opens the same panel on the vocal tract that can close; its sentences are
// VOCAL_DEV_NOTE, from docs/vocal-development.md.

/**
 * @typedef {{key: string, label: string, title: string, env: string, strategy: string,
 *   also?: string[], updates: number | null, speed: number, fig2: boolean,
 *   compare: null | string, curiosity?: string, params?: Record<string, any>, button?: boolean, setting?: string, place?: string,
 *   babbling?: {env: string, condition: string, iterations: number, distractors?: string, imitation?: boolean},
 *   note: string}} Preset
 *   `updates`: the run length (the run pauses there; null: none); `fig2`: the Fig. 2 strip is shown;
 *   `compare`: the comparison's plan (js/compare.js, plans(): the preset's view is the comparison);
 *   `also`: the other strategies the note asks for (the preset holds with them too);
 *   `curiosity`: the pair of the "does curiosity help?" view (js/curiosity.js) the preset opens;
 *   `params`: the fields the preset sets away from their defaults; `button: false`: no button of
 *   its own in the presets bar (the curiosity view's Setting menu lists it, as `setting` when given);
 *   `place: 'tabs'`: its button beside the environment tabs, not among the paper's figures;
 *   `babbling`: the run of model babbling the preset opens in its panel (js/babbling.js: `env` one
 *   of BabblingLab.envs(), with its own options; the page's own run stays paused at the
 *   environment's defaults).
 */

/** The sentences of "Curiosity and the noisy TV", from the study of docs/tool-use.md (seeds 20–39, 20 paired seeds). */
export const NOISY_TV_NOTE = 'Curiosity and the noisy TV (not in the paper: Forestier et al., JMLR 2022): the arm picks which object to set itself a goal for by how fast its success on it changes (active model babbling, AMB), while a cat and a dog wander at random whatever it does and eight objects never move. '
  + 'Look at the goals per module: the still objects stay at their floor of uniform choices and the goals move from the hand to the sticks, but the cat and the dog are not ignored (in babble’s study of 20 seeds they take 0.11 of AMB’s goals over the first 10,000 iterations and 0.07 after, 2.6–2.8 times their floor). '
  + 'Yet by 100,000 iterations AMB has explored the sticks nearly twice as much as random model babbling (0.082 and 0.089 of their cells against 0.044 and 0.048), and the distractors cost it 0.013 of a stick’s cells where they cost random model babbling 0.068; the toys, which only a held stick moves, are barely explored by anyone in 100,000 iterations.';

/** The sentences of "Vocal development", from the study of docs/vocal-development.md (seeds 20–39, 20 paired seeds). */
export const VOCAL_DEV_NOTE = 'Vocal development (not in the paper: what its authors did next, Moulin-Frier, Nguyen & Oudeyer 2014): the vocal tract babbles with a glottis that phonates only with enough pressure and adduction and a tract that can close, choosing goals for its formants, its loudness, its closures or the caregiver’s vowels by how fast its success on each changes. '
  + 'Look at the timeline: in babble’s study of 20 seeds the paper’s sequence did not self-organize — voicing comes at once (89 % of the first 1,000 productions), articulated proto-syllables stay near 6 % (random commands: 3 %) — and imitation came first, not last: it took 0.55 of the goals at 10,000 iterations, then 0.06 once the vowels stopped improving. '
  + 'Yet the caregiver pays: at 100,000 iterations the error on its vowels is 0.012 against 0.108 without it. Press “Listen to its day” to hear a few productions of each kind.';

/** The sentences of "M or S?", from the study of docs/adaptive.md (seeds 20–39, 20 paired seeds). */
export const ADAPTIVE_NOTE = 'M or S? (not in the paper: its Section VI) ADAPTIVE-RIAC chooses at every iteration whether to try a motor command (X = M, as motor babbling) or a goal (X = S, as goal babbling), by the competence progress of each, here on the arm with a goal box four times wider, where most goals cannot be reached. '
  + 'Look at the strip of its choices below: in babble’s study of 20 seeds it chose M only 27 % of the time in this setting (40 % with the paper’s box), so it ended worse than motor babbling (a final error of 0.091 against ACTUATOR-RIAC’s 0.074) though better than both goal strategies (SAGG-RIAC 0.115).';

/** @type {Preset[]} */
export const PRESETS = [
  {
    key: 'fig1',
    label: 'Fig. 1',
    title: "The arm's reachable space: 100,000 random motor commands",
    env: 'arm',
    strategy: 'actuator-random',
    updates: 250,
    speed: 1000,
    fig2: false,
    compare: null,
    note: 'Fig. 1: the arm moves its 7 joints at random 100,000 times (250 updates of 400 movements), and each white dot is a place its hand reached. '
      + 'Look at how the dots crowd in front of the arm and thin out behind it: random motor commands seldom reach the places behind the base.',
  },
  {
    key: 'fig2',
    label: 'Fig. 2',
    title: 'Curious goal babbling on the arm, one panel every 100 updates',
    env: 'arm',
    strategy: 'sagg-riac',
    updates: 600,
    speed: 2000,
    fig2: true,
    compare: null,
    note: 'Fig. 2: the arm chooses its own goals where it makes progress (SAGG-RIAC) for 600 updates, and the strip below the view keeps one picture every 100 updates. '
      + 'Look at the warm colours, where it sets its goals: they start at easy places in front of the arm (a fifth behind the base, against a third for random goals) and spread to harder ones behind it, as in the paper.',
  },
  {
    key: 'fig4',
    label: 'Fig. 4',
    title: 'The four strategies compared on the vocal tract: a quick comparison (3 seeds × 200 updates) beside the precomputed one (10 seeds × 500 updates)',
    env: 'vocal',
    strategy: 'sagg-riac',
    updates: 500,
    speed: 400,
    fig2: false,
    compare: 'quick',
    note: 'Fig. 4: the four strategies of Table I learn the vocal tract in a quick comparison (3 seeds × 200 updates, under a minute) that streams in below, beside the precomputed one (10 seeds × 500 updates). '
      + 'Look at the curves as they come in: choosing goals among sounds (SAGG) ends with a lower error than choosing motor commands (ACTUATOR), and the table under each plot says which differences are larger than the noise of so few seeds.',
  },
  {
    key: 'fig5',
    label: 'Fig. 5',
    title: "The vocal tract's sensorimotor model after 500 updates of curious goal babbling",
    env: 'vocal',
    strategy: 'sagg-riac',
    also: ['actuator-random'],
    updates: 500,
    speed: 2000,
    fig2: false,
    compare: null,
    note: 'Fig. 5: the vocal tract babbles by choosing sounds to aim at (SAGG-RIAC) for 500 updates; the yellow ellipses are what it has learned, drawn on the vowel chart. '
      + 'Look at how orderly they lie over the reached sounds, then pick ACTUATOR-RANDOM in the Strategy menu and play again: choosing motor commands leaves them disorganised, as in the paper.',
  },
  {
    key: 'help',
    label: 'Does curiosity help?',
    place: 'tabs',
    setting: 'the vocal tract, the paper’s box',
    title: 'Does curiosity help? A curious and a random goal-babbling agent side by side on the same seed, the vocal tract, the paper’s goal box',
    env: 'vocal',
    strategy: 'sagg-riac',
    updates: 500,
    speed: 2000,
    fig2: false,
    compare: null,
    curiosity: 'goals',
    note: 'Does curiosity help? A curious agent (SAGG-RIAC) and a random one (SAGG-RANDOM) learn the vocal tract side by side on the same seed with the paper’s goal box, and 19 more seeds follow in the background. '
      + 'Look at where each sends its goals (the glow) and how many of them are reachable, then at the table: seed by seed, it says whether the curious agent ends lower and whether the difference is larger than the noise.',
  },
  {
    key: 'help-arm',
    label: 'the arm, the paper’s box',
    button: false,
    title: 'The same on the 7-joint arm',
    env: 'arm',
    strategy: 'sagg-riac',
    updates: 500,
    speed: 2000,
    fig2: false,
    compare: null,
    curiosity: 'goals',
    note: 'Does curiosity help on the arm? SAGG-RIAC and SAGG-RANDOM reach for goals side by side on the same seed with the paper’s goal box, and 19 more seeds follow in the background. '
      + 'Look at the curious agent’s goals gathering in front of the arm first, where reaching is easy, and at the table for the paired difference of the final errors.',
  },
  {
    key: 'help-x4',
    label: 'the vocal tract, a goal box ×4 (goal babbling only)',
    button: false,
    title: 'The vocal tract with a goal box four times wider (most goals unreachable): goal babbling only',
    env: 'vocal',
    strategy: 'sagg-riac',
    updates: 500,
    speed: 2000,
    fig2: false,
    compare: null,
    curiosity: 'goals',
    params: { choice_scale: 4 },
    note: 'Does curiosity help when most goals are out of reach? SAGG-RIAC and SAGG-RANDOM on the vocal tract with a goal box four times wider, where 96 % of uniform goals cannot be reached. '
      + 'Look at the share of reachable goals: the random agent wastes almost all of its goals, the curious one finds the reachable sounds, and the table shows the larger difference.',
  },
  {
    key: 'distractors',
    label: 'Curiosity and distractors',
    place: 'tabs',
    title: 'Not in the paper: the arm in a playground with a toy and two distractors, choosing which object to set goals for by its progress (MODULAR-RIAC, docs/modules.md)',
    env: 'playground',
    strategy: 'modular-riac',
    also: ['modular-random'],
    updates: 40,
    speed: 1000,
    fig2: false,
    compare: null,
    note: 'Curiosity and distractors (not in the paper): the arm picks which object to set itself a goal for — its hand, a toy it can carry, a ball that wanders at random, a ball that never moves — by how fast its success on it changes (MODULAR-RIAC), for 40 updates. '
      + 'Look at the goals per module below the learning curve: in babble’s runs (20 seeds) the wandering ball gets a third of the goals, more than any other object, because its random success looks like progress (the “noisy TV”), and the still ball is left only a little (23 % against a fair 25 %); pick MODULAR-RANDOM in the Strategy menu for the even quarters.',
  },
  {
    key: 'noisy-tv',
    label: 'Curiosity and the noisy TV',
    place: 'tabs',
    title: 'Not in the paper: the Arm-Tool-Toy environment of Forestier et al. (JMLR 2022), active model babbling with a cat and a dog that wander at random and eight still objects (docs/tool-use.md)',
    env: 'arm',
    strategy: 'sagg-riac',
    updates: null,
    speed: 400,
    fig2: false,
    compare: null,
    babbling: { env: 'tool-use', condition: 'modular-riac', distractors: 'both', iterations: 100000 },
    note: NOISY_TV_NOTE,
  },
  {
    key: 'adaptive',
    label: 'M or S?',
    place: 'tabs',
    title: 'Not in the paper: ADAPTIVE-RIAC chooses its choice space, M or S, as it runs; the arm with a goal box ×4 (docs/adaptive.md)',
    env: 'arm',
    strategy: 'adaptive-riac',
    updates: 500,
    speed: 2000,
    fig2: false,
    compare: null,
    params: { choice_scale: 4 },
    note: ADAPTIVE_NOTE,
  },
  {
    key: 'vocal-development',
    label: 'Vocal development',
    place: 'tabs',
    title: 'Not in the paper: the vocal tract that can be silent and can close, model babbling with a caregiver (docs/vocal-development.md)',
    env: 'vocal',
    strategy: 'sagg-riac',
    updates: null,
    speed: 400,
    fig2: false,
    compare: null,
    babbling: { env: 'vocal-development', condition: 'modular-riac', imitation: true, iterations: 100000 },
    note: VOCAL_DEV_NOTE,
  },
];

/**
 * A preset by its key (the URL's value), or null.
 * @param {string | null} key
 * @returns {Preset | null}
 */
export function presetNamed(key) {
  return PRESETS.find((p) => p.key === key) || null;
}

/**
 * The preset the settings still are, if any: same environment, strategy and run length, and
 * every parameter at the paper's value (or the preset's own, `params`).
 * @param {string | null} key  the preset last chosen
 * @param {{env: string, strategy: string, until: number | null, params: Record<string, any>}} settings
 * @param {Record<string, any>} defaults  the paper's values
 * @returns {string | null}
 */
export function presetOf(key, settings, defaults) {
  const p = presetNamed(key);
  const strategies = [p ? p.strategy : null, ...((p && p.also) || [])];
  if (!p || p.env !== settings.env || !strategies.includes(settings.strategy) || p.updates !== settings.until) return null;
  const own = Object.assign({}, defaults, p.params || {});
  return Object.entries(settings.params).every(([k, v]) => v === own[k]) ? p.key : null;
}
