# The WebXR client: TypeScript from schema/*.fbs (flatc --ts), type-checked with tsc and
# bundled by vite into ${FLOCKXR_WEB_DIST} (production: no test hooks); with the browser tests,
# also `vite build --mode test` into ${FLOCKXR_WEB_TEST_DIST} (the hooks they drive). The npm packages come from scripts/install-deps.sh
# (npm ci against package-lock.json).
find_program(FLOCKXR_NPX npx REQUIRED)
find_program(FLOCKXR_NODE node REQUIRED)
set(web_dir ${CMAKE_CURRENT_SOURCE_DIR})
if(NOT EXISTS ${web_dir}/node_modules/vite)
  message(FATAL_ERROR "webxr/node_modules is missing: run scripts/install-deps.sh (it runs npm ci in webxr/)")
endif()
file(GLOB_RECURSE web_sources CONFIGURE_DEPENDS ${web_dir}/src/*.ts ${web_dir}/src/*.css)
list(FILTER web_sources EXCLUDE REGEX "/src/generated/")
file(GLOB schemas CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schema/*.fbs)
add_custom_command(
  OUTPUT ${FLOCKXR_WEB_DIST}/index.html
  COMMAND ${CMAKE_COMMAND} -E env FLATC=$<TARGET_FILE:flatbuffers::flatc> ${FLOCKXR_NODE} scripts/gen-schema.mjs
  COMMAND ${FLOCKXR_NPX} --no-install tsc --noEmit
  COMMAND ${FLOCKXR_NPX} --no-install vite build --logLevel warn --outDir ${FLOCKXR_WEB_DIST} --emptyOutDir
  WORKING_DIRECTORY ${web_dir}
  DEPENDS ${web_sources} ${schemas} ${web_dir}/index.html ${web_dir}/vite.config.ts ${web_dir}/tsconfig.json
          ${web_dir}/package-lock.json ${web_dir}/scripts/gen-schema.mjs
  COMMENT "webxr: flatc --ts, tsc, vite build -> ${FLOCKXR_WEB_DIST}"
  VERBATIM)
add_custom_target(flockxr-webxr ALL DEPENDS ${FLOCKXR_WEB_DIST}/index.html)

# The test build reuses the generated TypeScript of the production build (one flatc run, never
# two at once in a parallel build).
if(FLOCKXR_BUILD_BROWSER_TESTS)
  add_custom_command(
    OUTPUT ${FLOCKXR_WEB_TEST_DIST}/index.html
    COMMAND ${FLOCKXR_NPX} --no-install vite build --mode test --logLevel warn --outDir ${FLOCKXR_WEB_TEST_DIST} --emptyOutDir
    WORKING_DIRECTORY ${web_dir}
    DEPENDS ${FLOCKXR_WEB_DIST}/index.html
    COMMENT "webxr: vite build --mode test -> ${FLOCKXR_WEB_TEST_DIST}"
    VERBATIM)
  add_custom_target(flockxr-webxr-test ALL DEPENDS ${FLOCKXR_WEB_TEST_DIST}/index.html)
  # After the production build, never beside it: its output is this rule's input, and two vite
  # builds of one project at once refuse each other ("Found another Vite build process").
  add_dependencies(flockxr-webxr-test flockxr-webxr)
endif()
