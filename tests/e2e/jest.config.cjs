// Browser end-to-end tests: headless Chromium against the built site.
const path = require('path');

module.exports = {
  rootDir: path.join(__dirname, '..', '..'),
  testMatch: ['<rootDir>/tests/e2e/**/*.test.js'],
  cacheDirectory: '<rootDir>/build/jest-cache',
  testTimeout: 120000,
  maxWorkers: 1,
};
