// End-to-end tests of the built page, served by `vite preview` on loopback, in Debian's Chromium.
// No retries: a flaky spec must be fixed, not hidden.
import { defineConfig } from '@playwright/test';

const PORT = Number(process.env.E2E_PORT || 4174);

export default defineConfig({
  testDir: './e2e',
  outputDir: './test-results',
  fullyParallel: true,
  workers: 2,
  retries: 0,
  forbidOnly: true,
  reporter: [['list']],
  // Sized for a newcomer's 2-core laptop that is busy with other work (the suite is run beside
  // two CPU-heavy processes before a change lands): one panel per test keeps each well inside.
  timeout: 60_000,
  expect: { timeout: 15_000 },
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    browserName: 'chromium',
    launchOptions: {
      executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
      args: [
        '--no-sandbox',
        '--disable-gpu',
        '--disable-quic',
        '--no-first-run',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
      ],
    },
    trace: 'off',
  },
  webServer: {
    // --bypass-lock: a `make serve` left running must not stop the suite.
    command: `npm --prefix ../web run preview -- --port ${PORT} --bypass-lock`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: false,
    timeout: 60_000,
    stdout: 'ignore',
  },
});
