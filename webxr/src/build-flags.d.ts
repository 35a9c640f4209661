/** True in the test build (`vite build --mode test`, see vite.config.ts): test hooks on. */
declare const __FLOCKXR_TEST_BUILD__: boolean;
