// The page's speed (`make bench`, not a test): tests/bench/page.spec.js prints what the user waits
// for (bytes and time until the first result, keystroke until everything is painted) against the
// built page, served as the e2e suite serves it, one test at a time so that none slows another.
import base from './playwright.config.js';

export default {
  ...base,
  testDir: './bench',
  workers: 1,
  fullyParallel: false,
  timeout: 600_000,
};
