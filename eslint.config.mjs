// ESLint for every JavaScript file of the repository (scripts/lint.sh, npm run lint).
// Formatting is Prettier's (.prettierrc.json); these rules catch mistakes.
import js from '@eslint/js';
import globals from 'globals';

// TEMPORARY, to be emptied by issue 11 (the widget kit): the files of web/ that
// today hold a function longer than 80 lines. In them max-lines-per-function
// only warns, so that npm test stays green until the widgets are split; every
// other file of web/ fails on it, so no new offender can appear. Remove a file
// from this list as soon as its functions are short; delete the list when empty.
const LONG_FUNCTIONS_UNTIL_ISSUE_11 = [
  'web/lib/lecture.js', // sketch 121 lines
  'web/lib/plot.js', // linePlot 164
  'web/lib/scene.js', // createStage 107
  'web/widgets/between.js', // mountBetween 165
  'web/widgets/bvh.js', // mountBvh 183
  'web/widgets/code.js', // mountCode 130
  'web/widgets/converter.js', // mountConverter 361
  'web/widgets/gimbal.js', // mountGimbal 160, ownControls 113
  'web/widgets/interpolation.js', // mountInterpolation 518, createGraphics 118
  'web/widgets/matrixcheck.js', // mountMatrixCheck 148
  'web/widgets/quatcalc.js', // mountQuatCalc 268
  'web/widgets/rodrigues.js', // mountRodrigues 213
  'web/widgets/rotvecinterp.js', // mountRotvecInterp 197
  'web/widgets/transform.js', // mountTransform 193
  'web/widgets/vectors.js', // mountVectors 131
  'web/widgets/viewer.js', // mountViewer 104
];

// TEMPORARY, to be emptied by issue 11: widgets being rewritten now, whose
// remaining no-shadow finding the rewrite removes (rodrigues.js: the
// parameter t of planePoint hides the translator t). Warn only there.
const SHADOWING_UNTIL_ISSUE_11 = ['web/widgets/rodrigues.js'];

const maxLines = { max: 80, skipBlankLines: false, skipComments: false };

export default [
  {
    ignores: ['node_modules/', 'build/', 'dist/', '**/*.gen.*'],
  },
  js.configs.recommended,
  {
    linterOptions: { reportUnusedDisableDirectives: 'error' },
    rules: {
      'no-shadow': 'error',
      'no-new-func': 'error',
      'no-eval': 'error',
    },
  },
  // Node: CommonJS by default (package.json has no "type"), .mjs as ES modules.
  {
    files: ['**/*.js', '**/*.cjs'],
    languageOptions: { sourceType: 'commonjs', globals: { ...globals.node } },
  },
  {
    files: ['**/*.mjs'],
    languageOptions: { sourceType: 'module', globals: { ...globals.node } },
  },
  // Jest test files and their helpers; the browser tests also hand functions
  // to page.evaluate, which run in the page.
  {
    files: ['tests/**/*.js', 'tests/**/*.cjs'],
    languageOptions: { globals: { ...globals.jest } },
  },
  {
    files: ['tests/e2e/**'],
    languageOptions: { globals: { ...globals.browser } },
  },
  // The page: ES modules in the browser; embed-resize.js is a classic script
  // a course page includes with <script src>.
  {
    files: ['web/**/*.js', 'tests/e2e/harness.js'],
    languageOptions: { sourceType: 'module', globals: { ...globals.browser } },
  },
  {
    files: ['web/embed-resize.js'],
    languageOptions: { sourceType: 'script' },
  },
  {
    files: ['web/**/*.js'],
    rules: { 'max-lines-per-function': ['error', maxLines] },
  },
  ...(LONG_FUNCTIONS_UNTIL_ISSUE_11.length
    ? [{ files: LONG_FUNCTIONS_UNTIL_ISSUE_11, rules: { 'max-lines-per-function': ['warn', maxLines] } }]
    : []),
  ...(SHADOWING_UNTIL_ISSUE_11.length ? [{ files: SHADOWING_UNTIL_ISSUE_11, rules: { 'no-shadow': 'warn' } }] : []),
];
