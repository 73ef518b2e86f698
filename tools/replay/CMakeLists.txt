# The 3D replay page's script (docs/viz.md): src/replay.js and three.js, at the version pinned in
# package-lock.json, bundled by esbuild (also pinned) into one minified file at build time.
# `npm ci` runs in the build tree (node_modules never enters the source tree) and needs the npm
# registry or npm's cache; `optiwb replay` then inlines the bundle, so a page needs no network.
option(OWB_BUILD_REPLAY "Bundle the 3D replay page's script (needs npm)" ON)
find_program(OWB_NPM npm)
set(OWB_REPLAY_BUNDLE "${CMAKE_CURRENT_BINARY_DIR}/replay.bundle.js" CACHE INTERNAL "")
if(OWB_BUILD_REPLAY AND OWB_NPM)
  set(stage ${CMAKE_CURRENT_BINARY_DIR})
  add_custom_command(
    OUTPUT ${stage}/node_modules/.package-lock.json
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
            ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${stage}
    COMMAND ${OWB_NPM} ci --no-audit --no-fund --ignore-scripts --loglevel=error
    WORKING_DIRECTORY ${stage}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    COMMENT "npm ci (three.js, esbuild) for the replay page"
    VERBATIM)
  add_custom_command(
    OUTPUT ${OWB_REPLAY_BUNDLE}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/src/replay.js ${stage}/replay.js
    COMMAND ${stage}/node_modules/.bin/esbuild replay.js --bundle --minify --format=iife
            --target=es2020 --legal-comments=eof --log-level=warning --outfile=${OWB_REPLAY_BUNDLE}
    WORKING_DIRECTORY ${stage}
    DEPENDS ${stage}/node_modules/.package-lock.json ${CMAKE_CURRENT_SOURCE_DIR}/src/replay.js
    COMMENT "Bundling the replay page's script"
    VERBATIM)
  add_custom_target(owb_replay_bundle ALL DEPENDS ${OWB_REPLAY_BUNDLE})
else()
  message(STATUS "optiwb: replay page not bundled (OWB_BUILD_REPLAY=${OWB_BUILD_REPLAY}, npm: ${OWB_NPM}); `optiwb replay` will say so")
  add_custom_target(owb_replay_bundle)
endif()
