import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['test/**/*.test.ts'],
    environment: 'node',
    // Two cores: two workers keep the suite fast without thrashing.
    maxWorkers: 2,
    testTimeout: 60_000,
  },
});
