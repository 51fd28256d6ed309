# The btfx command's contract: --help everywhere, exit codes 0 / 1 (runtime) / 2 (usage, bad input),
# errors that name the file at fault.
set(scratch ${CMAKE_BINARY_DIR}/test-output/cli)
file(MAKE_DIRECTORY ${scratch})

# btfx_cli_test(name RC code [STDERR regex] [STDOUT regex] [LABELS l] ARGS args...)
function(btfx_cli_test name)
  cmake_parse_arguments(ARG "" "RC;STDERR;STDOUT" "ARGS;LABELS" ${ARGN})
  set(defs -DEXPECT_RC=${ARG_RC})
  if(DEFINED ARG_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${ARG_STDERR}")
  endif()
  if(DEFINED ARG_STDOUT)
    list(APPEND defs "-DEXPECT_STDOUT=${ARG_STDOUT}")
  endif()
  string(REPLACE ";" "|" args "$<TARGET_FILE:btfx>;${ARG_ARGS}")
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${args}" ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
  if(NOT ARG_LABELS)
    set(ARG_LABELS cpu)
  endif()
  set_tests_properties(cli.${name} PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
endfunction()

btfx_cli_test(no_subcommand RC 2 ARGS)
btfx_cli_test(unknown_subcommand RC 2 ARGS frobnicate)
btfx_cli_test(help RC 0 STDOUT "Subcommands:" ARGS --help)
foreach(command demo diff device)
  btfx_cli_test(${command}_help RC 0 STDOUT "Usage:" ARGS ${command} --help)
endforeach()
btfx_cli_test(bad_option_value RC 2 ARGS diff a.png b.png --tolerance 999)
btfx_cli_test(diff_missing_file RC 2 STDERR "no-such-image\\.png: no such image file" ARGS diff ${scratch}/no-such-image.png ${PROJECT_SOURCE_DIR}/tests/references/lit_torus.png)
btfx_cli_test(diff_same RC 0 STDOUT "PSNR inf dB.*pass" ARGS diff ${PROJECT_SOURCE_DIR}/tests/references/lit_torus.png ${PROJECT_SOURCE_DIR}/tests/references/lit_torus.png)
btfx_cli_test(device RC 0 STDOUT "device: " LABELS gpu ARGS device --validate)
btfx_cli_test(demo RC 0 STDOUT "render post box at novel_0.*PSNR" LABELS gpu
              ARGS demo --validate --size 192 144 --polygons 2 --mesh-polygons 300 -o ${scratch}/demo)

# With no Vulkan driver at all the command says so and exits 1 (the loader finds no ICD here).
add_test(NAME cli.no_vulkan_device COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:btfx>|device" -DEXPECT_RC=1
                                           "-DEXPECT_STDERR=btfx: error: .*(Vulkan|device)" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set_tests_properties(cli.no_vulkan_device PROPERTIES LABELS cpu
                     ENVIRONMENT "VK_DRIVER_FILES=${scratch}/no-such-icd.json;VK_ICD_FILENAMES=${scratch}/no-such-icd.json;ASAN_OPTIONS=detect_leaks=0")

# .ci/run must run exactly the README's test command.
add_test(NAME readme.ci_runs_the_readme_test_command
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_matches_ci.cmake)
set_tests_properties(readme.ci_runs_the_readme_test_command PROPERTIES LABELS cpu)

# The window: without a display it fails cleanly (exit 1); under Xvfb it presents frames with validation on.
btfx_cli_test(view_help RC 0 STDOUT "Usage:" ARGS view --help)
btfx_cli_test(view_without_display RC 1 STDERR "cannot open a window" ARGS view --frames 1)
set_property(TEST cli.view_without_display PROPERTY ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:")
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME cli.view_under_xvfb
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${XVFB_RUN}|-a|$<TARGET_FILE:btfx>|view|--validate|--frames|5|--size|200|150"
                 -DEXPECT_RC=0 "-DEXPECT_STDOUT=5 frames in" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set_tests_properties(cli.view_under_xvfb PROPERTIES LABELS "gpu;window" ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)

# btfx render end to end: a synthetic raw database, compressed by 3D TPE, rendered from a scene file,
# and compared with its reference image.
file(READ ${PROJECT_SOURCE_DIR}/scenes/synthetic_strip.json strip_scene_text)
btfx_cli_test(render_help RC 0 STDOUT "Usage:" ARGS render --help)
btfx_cli_test(render_make_db RC 0 ARGS bench compress --polygons 4 --write-db ${scratch}/strip.btfdb)
btfx_cli_test(render_make_model RC 0 STDOUT "4 polygons" ARGS compress ${scratch}/strip.btfdb -o ${scratch}/strip.btfm --method tpe3)
btfx_cli_test(render_strip RC 0 STDOUT "rendered" LABELS gpu
              ARGS render ${PROJECT_SOURCE_DIR}/scenes/synthetic_strip.json --model ${scratch}/strip.btfm -o ${scratch}/strip.png --validate)
btfx_cli_test(render_strip_matches_reference RC 0 STDOUT "pass"
              ARGS diff ${scratch}/strip.png ${PROJECT_SOURCE_DIR}/tests/references/synthetic_strip.png)
set_tests_properties(cli.render_make_db PROPERTIES FIXTURES_SETUP strip_db)
set_tests_properties(cli.render_make_model PROPERTIES FIXTURES_REQUIRED strip_db FIXTURES_SETUP strip_model)
set_tests_properties(cli.render_strip PROPERTIES FIXTURES_REQUIRED strip_model FIXTURES_SETUP strip_image)
set_tests_properties(cli.render_strip_matches_reference PROPERTIES FIXTURES_REQUIRED strip_image)
btfx_cli_test(render_missing_model RC 2 STDERR "no-such\\.btfm"
              ARGS render ${PROJECT_SOURCE_DIR}/scenes/synthetic_strip.json --model ${scratch}/no-such.btfm -o ${scratch}/x.png)
file(WRITE ${scratch}/bad_scene.json "{\"camera\": {\"K\": [1, 2, 3]}}")
btfx_cli_test(render_bad_scene RC 2 STDERR "bad_scene\\.json: camera\\.K: expected an array of 9 numbers"
              ARGS render ${scratch}/bad_scene.json --model ${scratch}/strip.btfm -o ${scratch}/x.png)
file(WRITE ${scratch}/skewed_scene.json "{\"camera\": {\"K\": [250,0,159.5,0,250,119.5,0,0,1], \"world_to_camera\": [2,0,0,0,0,1,0,0,0,0,1,3,0,0,0,1], \"image_size\": [32, 24]}, \"light\": {\"direction\": [0,1,0]}}")
string(REPLACE "\"light\":" "\"view_elevation_start_deg\": 1000, \"light\":" far_scene "${strip_scene_text}")
file(WRITE ${scratch}/far_scene.json "${far_scene}")
btfx_cli_test(render_elevation_out_of_range RC 2
              STDERR "far_scene\\.json: view_elevation_start_deg: expected a number in \\[-90, 90\\], got 1000"
              ARGS render ${scratch}/far_scene.json --model ${scratch}/strip.btfm -o ${scratch}/x.png)
btfx_cli_test(render_non_rigid_camera RC 2 STDERR "camera\\.world_to_camera: expected a rigid transform"
              ARGS render ${scratch}/skewed_scene.json --model ${scratch}/strip.btfm -o ${scratch}/x.png)
file(READ ${PROJECT_SOURCE_DIR}/scenes/synthetic_strip.json strip_scene)
string(REPLACE "\"turntable_deg\": 0" "\"turntable_deg\": 0, \"twist_deg_per_unit\": 20" twisted_scene "${strip_scene}")
file(WRITE ${scratch}/twisted_strip.json "${twisted_scene}")
btfx_cli_test(render_twisted RC 0 STDOUT "rendered" LABELS gpu
              ARGS render ${scratch}/twisted_strip.json --model ${scratch}/strip.btfm -o ${scratch}/twisted.exr --validate)
set_tests_properties(cli.render_twisted PROPERTIES FIXTURES_REQUIRED strip_model)

# A deformed mesh from a file (scene "deformed_mesh"): the strip's own positions render exactly the
# undeformed reference; a bent strip renders; a mesh of another topology is refused, naming the file.
function(btfx_strip_ply name header_faces)
  set(ply "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n")
  string(APPEND ply "element face ${header_faces}\nproperty list uchar int vertex_indices\nend_header\n")
  foreach(v RANGE 5)
    math(EXPR x "${v} / 2")
    math(EXPR y "${v} % 2")
    list(GET ARGN ${v} z)
    string(APPEND ply "${x} ${y} ${z}\n")
  endforeach()
  file(WRITE ${scratch}/${name}.ply "${ply}")
endfunction()
btfx_strip_ply(strip_same 4 0 0 0 0 0 0)
file(APPEND ${scratch}/strip_same.ply "3 0 1 2\n3 1 3 2\n3 2 3 4\n3 3 5 4\n")
btfx_strip_ply(strip_bent 4 0 0 0.2 0.2 0.8 0.8)
file(APPEND ${scratch}/strip_bent.ply "3 0 1 2\n3 1 3 2\n3 2 3 4\n3 3 5 4\n")
btfx_strip_ply(strip_other 4 0 0 0 0 0 0)
file(APPEND ${scratch}/strip_other.ply "3 0 1 2\n3 1 3 2\n3 2 3 4\n3 4 3 5\n")
foreach(mesh strip_same strip_bent strip_other)
  string(REPLACE "\"turntable_deg\": 0" "\"turntable_deg\": 0, \"deformed_mesh\": \"${mesh}.ply\"" scene "${strip_scene}")
  file(WRITE ${scratch}/${mesh}.json "${scene}")
endforeach()
btfx_cli_test(render_deformed_file_identity RC 0 STDOUT "rendered" LABELS gpu
              ARGS render ${scratch}/strip_same.json --model ${scratch}/strip.btfm -o ${scratch}/strip_same.png --validate)
btfx_cli_test(render_deformed_file_identity_matches RC 0 STDOUT "pass"
              ARGS diff ${scratch}/strip_same.png ${PROJECT_SOURCE_DIR}/tests/references/synthetic_strip.png)
btfx_cli_test(render_deformed_file_bent RC 0 STDOUT "rendered" LABELS gpu
              ARGS render ${scratch}/strip_bent.json --model ${scratch}/strip.btfm -o ${scratch}/strip_bent.png --validate)
btfx_cli_test(render_deformed_file_bent_differs RC 1 STDOUT "fail"
              ARGS diff ${scratch}/strip_bent.png ${PROJECT_SOURCE_DIR}/tests/references/synthetic_strip.png)
btfx_cli_test(render_deformed_file_wrong_topology RC 2 STDERR "strip_other\\.ply: face 3: .*not the model's topology"
              ARGS render ${scratch}/strip_other.json --model ${scratch}/strip.btfm -o ${scratch}/x.png)
set_tests_properties(cli.render_deformed_file_identity cli.render_deformed_file_bent cli.render_deformed_file_wrong_topology
                     PROPERTIES FIXTURES_REQUIRED strip_model)
set_tests_properties(cli.render_deformed_file_identity PROPERTIES FIXTURES_SETUP strip_same_image)
set_tests_properties(cli.render_deformed_file_identity_matches PROPERTIES FIXTURES_REQUIRED strip_same_image)
set_tests_properties(cli.render_deformed_file_bent PROPERTIES FIXTURES_SETUP strip_bent_image)
set_tests_properties(cli.render_deformed_file_bent_differs PROPERTIES FIXTURES_REQUIRED strip_bent_image)

# The factored path draws the decode path's picture of the strip (the reference was made by the decode path).
btfx_cli_test(render_factored RC 0 STDOUT "factored path" LABELS gpu
              ARGS render ${PROJECT_SOURCE_DIR}/scenes/synthetic_strip.json --model ${scratch}/strip.btfm --path factored
                   -o ${scratch}/strip_factored.png --validate)
btfx_cli_test(render_factored_matches RC 0 STDOUT "pass"
              ARGS diff ${scratch}/strip_factored.png ${PROJECT_SOURCE_DIR}/tests/references/synthetic_strip.png)
set_tests_properties(cli.render_factored PROPERTIES FIXTURES_REQUIRED strip_model FIXTURES_SETUP strip_factored_image)
set_tests_properties(cli.render_factored_matches PROPERTIES FIXTURES_REQUIRED strip_factored_image)

# The frame-time benchmark runs (its timings are printed, never checked).
btfx_cli_test(bench_render RC 0 STDOUT "factored moving" LABELS gpu
              ARGS bench render ${scratch}/strip.btfm --size 64 48 --frames 2 --warmup 0 --terms 2 --validate)
set_tests_properties(cli.bench_render PROPERTIES FIXTURES_REQUIRED strip_model)
# --paths as the README writes it: a comma-separated list.
btfx_cli_test(bench_render_paths_list RC 0 STDOUT "factored still" LABELS gpu
              ARGS bench render ${scratch}/strip.btfm --size 32 24 --frames 1 --warmup 0 --paths decode,factored)
set_tests_properties(cli.bench_render_paths_list PROPERTIES FIXTURES_REQUIRED strip_model)

# btfx compress and btfx inspect: a small synthetic database with alpha on some polygons, compressed
# and inspected; missing, truncated and bad input exit 2 naming the file, and a failed compression
# leaves no model behind.
btfx_cli_test(compress_help RC 0 STDOUT "--rss-per-texture" ARGS compress --help)
btfx_cli_test(inspect_help RC 0 STDOUT "Usage:" ARGS inspect --help)
btfx_cli_test(compress_make_db RC 0 STDOUT "3 synthetic polygons"
              ARGS bench compress --polygons 3 --alpha 0.7 --seed 5 --write-db ${scratch}/cz.btfdb)
btfx_cli_test(compress_tpe3 RC 0 STDOUT "cz\\.btfm: 3 polygons x 3 channels, tpe3, [0-9.]+ terms per tensor, alpha on [1-3] polygons"
              ARGS compress ${scratch}/cz.btfdb -o ${scratch}/cz.btfm --method tpe3 --threads 2)
btfx_cli_test(inspect_tpe3 RC 0
              STDOUT "version 5, 3 polygons.*view elevations from 15 deg, light elevations from 10 deg.*textures present.*alpha: [1-3] of 3 polygons translucent.*alpha:tpe3 .*tpe3 +9 "
              ARGS inspect ${scratch}/cz.btfm)
# Reproducible bytes: the same database and options give the same model with 1 or 2 threads (timing is
# printed, not stored).
btfx_cli_test(compress_tpe3_one_thread RC 0 STDOUT "time: [0-9.]+ s wall"
              ARGS compress ${scratch}/cz.btfdb -o ${scratch}/cz-1.btfm --method tpe3 --threads 1)
add_test(NAME cli.compress_same_bytes_any_threads COMMAND ${CMAKE_COMMAND} -E compare_files ${scratch}/cz.btfm ${scratch}/cz-1.btfm)
set_tests_properties(cli.compress_same_bytes_any_threads PROPERTIES LABELS cpu FIXTURES_REQUIRED "cz_model;cz_model_1")
set_tests_properties(cli.compress_tpe3_one_thread PROPERTIES FIXTURES_REQUIRED cz_db FIXTURES_SETUP cz_model_1)
btfx_cli_test(compress_best RC 0 STDOUT "3 polygons x 3 channels, best"
              ARGS compress ${scratch}/cz.btfdb -o ${scratch}/cz-best.btfm --method best --max-terms 64)
# Across MPI ranks (cluster/): 2 and 3 ranks on this machine give the single-process bytes (CI runs as
# root, hence --allow-run-as-root; --oversubscribe lets 3 ranks share 2 cores). Both with tpe3: rank 0's
# merge does not depend on the method (the best method's choice is made per polygon, on its rank).
foreach(run "mpi_two_ranks;2;tpe3;cz.btfm;256" "mpi_three_ranks;3;tpe3;cz.btfm;256")
  list(GET run 0 name)
  list(GET run 1 ranks)
  list(GET run 2 method)
  list(GET run 3 single)
  list(GET run 4 max_terms)
  add_test(NAME cli.compress_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${MPIEXEC_EXECUTABLE}|--allow-run-as-root|--oversubscribe|${MPIEXEC_NUMPROC_FLAG}|${ranks}|$<TARGET_FILE:btfx>|compress|${scratch}/cz.btfdb|-o|${scratch}/cz-${name}.btfm|--method|${method}|--max-terms|${max_terms}"
                   -DEXPECT_RC=0 "-DEXPECT_STDOUT=3 polygons x 3 channels, ${method}.*${ranks} MPI ranks" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
  add_test(NAME cli.compress_${name}_same_bytes COMMAND ${CMAKE_COMMAND} -E compare_files ${scratch}/${single} ${scratch}/cz-${name}.btfm)
  set_tests_properties(cli.compress_${name} PROPERTIES LABELS cpu ENVIRONMENT ASAN_OPTIONS=detect_leaks=0
                       FIXTURES_REQUIRED cz_db FIXTURES_SETUP cz_${name})
  set_tests_properties(cli.compress_${name}_same_bytes PROPERTIES LABELS cpu FIXTURES_REQUIRED "cz_${name};cz_model")
endforeach()
add_test(NAME cli.compress_make_truncated
         COMMAND sh -c "head -c 5000 '${scratch}/cz.btfdb' > '${scratch}/cz-cut.btfdb' && head -c 3000 '${scratch}/cz.btfm' > '${scratch}/cz-cut.btfm' && rm -f '${scratch}/cz-cut-out.btfm'")
set_tests_properties(cli.compress_make_truncated PROPERTIES LABELS cpu)
btfx_cli_test(compress_truncated_db RC 2 STDERR "cz-cut\\.btfdb: size: truncated"
              ARGS compress ${scratch}/cz-cut.btfdb -o ${scratch}/cz-cut-out.btfm)
add_test(NAME cli.compress_failure_leaves_no_model COMMAND sh -c "test ! -e '${scratch}/cz-cut-out.btfm'")
set_tests_properties(cli.compress_failure_leaves_no_model PROPERTIES LABELS cpu)
btfx_cli_test(inspect_truncated_model RC 2 STDERR "cz-cut\\.btfm: [a-z]+: .*(truncated|size does not match)"
              ARGS inspect ${scratch}/cz-cut.btfm)
btfx_cli_test(compress_missing_db RC 2 STDERR "no-such\\.btfdb: cannot open"
              ARGS compress ${scratch}/no-such.btfdb -o ${scratch}/x.btfm)
btfx_cli_test(inspect_missing_model RC 2 STDERR "no-such\\.btfm: cannot open" ARGS inspect ${scratch}/no-such.btfm)
btfx_cli_test(inspect_not_a_model RC 2 STDERR "cz\\.btfdb: magic: not a btfx compressed model" ARGS inspect ${scratch}/cz.btfdb)
btfx_cli_test(compress_bad_method RC 2 STDERR "--method" ARGS compress ${scratch}/cz.btfdb -o ${scratch}/x.btfm --method nope)
btfx_cli_test(compress_bad_max_terms RC 2 STDERR "--max-terms" ARGS compress ${scratch}/cz.btfdb -o ${scratch}/x.btfm --max-terms 0)
btfx_cli_test(bench_missing_db RC 2 STDERR "no-such\\.btfdb: cannot open" ARGS bench compress --db ${scratch}/no-such.btfdb)
# A method list without all of best-of's inputs (svd, tpe3, tpe4) runs its rows and says best-of is left out.
btfx_cli_test(bench_svd_only RC 0 STDOUT "svd .*best-of: left out" ARGS bench compress --polygons 2 --methods svd)
# Lum/chroma colour: the model says so, and a render of it matches the RGB model's.
btfx_cli_test(compress_lumchroma RC 0 STDOUT "3 polygons x 3 channels, tpe3"
              ARGS compress ${scratch}/cz.btfdb -o ${scratch}/cz-ycc.btfm --method tpe3 --colour lumchroma)
btfx_cli_test(inspect_lumchroma RC 0 STDOUT "colour: lum/chroma" ARGS inspect ${scratch}/cz-ycc.btfm)
btfx_cli_test(inspect_rgb RC 0 STDOUT "colour: RGB" ARGS inspect ${scratch}/cz.btfm)
btfx_cli_test(compress_bad_colour RC 2 ARGS compress ${scratch}/cz.btfdb -o ${scratch}/cz-bad.btfm --colour hsv)
# Colour as a mode (issue 20): one tensor per polygon for its three channels; its alpha is tpe3.
btfx_cli_test(compress_colour RC 0 STDOUT "3 polygons x 3 channels, colour"
              ARGS compress ${scratch}/cz.btfdb -o ${scratch}/cz-colour.btfm --method colour --dc factored --bits auto --zstd)
btfx_cli_test(inspect_colour RC 0 STDOUT "alpha:tpe3 .*colour +[0-9]" ARGS inspect ${scratch}/cz-colour.btfm)
set_tests_properties(cli.compress_colour PROPERTIES FIXTURES_REQUIRED cz_db FIXTURES_SETUP cz_colour)
set_tests_properties(cli.inspect_colour PROPERTIES FIXTURES_REQUIRED cz_colour)
set_tests_properties(cli.compress_lumchroma PROPERTIES FIXTURES_REQUIRED cz_db FIXTURES_SETUP cz_ycc)
set_tests_properties(cli.inspect_lumchroma PROPERTIES FIXTURES_REQUIRED cz_ycc)
set_tests_properties(cli.inspect_rgb PROPERTIES FIXTURES_REQUIRED cz_model)
set_tests_properties(cli.compress_make_db PROPERTIES FIXTURES_SETUP cz_db)
set_tests_properties(cli.compress_tpe3 cli.compress_best PROPERTIES FIXTURES_REQUIRED cz_db FIXTURES_SETUP cz_model)
set_tests_properties(cli.inspect_tpe3 cli.inspect_not_a_model PROPERTIES FIXTURES_REQUIRED "cz_db;cz_model")
set_tests_properties(cli.compress_make_truncated PROPERTIES FIXTURES_REQUIRED "cz_db;cz_model" FIXTURES_SETUP cz_cut)
set_tests_properties(cli.compress_truncated_db cli.inspect_truncated_model PROPERTIES FIXTURES_REQUIRED cz_cut)
set_tests_properties(cli.compress_truncated_db PROPERTIES FIXTURES_SETUP cz_cut_out)
set_tests_properties(cli.compress_failure_leaves_no_model PROPERTIES FIXTURES_REQUIRED cz_cut_out)
# The raw database itself, uncompressed, through the same decode pass: within 2 codes of the compressed
# strip's image (3D TPE at the paper's threshold; measured 60.6 dB), and the factored path refuses it.
btfx_cli_test(render_database RC 0 STDOUT "rendered .*strip\\.btfdb" LABELS gpu
              ARGS render ${PROJECT_SOURCE_DIR}/scenes/synthetic_strip.json --database ${scratch}/strip.btfdb -o ${scratch}/strip_raw.png --validate)
btfx_cli_test(render_database_near_model RC 0 STDOUT "pass"
              ARGS diff ${scratch}/strip_raw.png ${PROJECT_SOURCE_DIR}/tests/references/synthetic_strip.png --tolerance 2)
btfx_cli_test(render_database_factored_refused RC 2 STDERR "strip\\.btfdb: .*factored path needs a compressed model"
              ARGS render ${PROJECT_SOURCE_DIR}/scenes/synthetic_strip.json --database ${scratch}/strip.btfdb --path factored -o ${scratch}/x.png)
set_tests_properties(cli.render_database cli.render_database_factored_refused PROPERTIES FIXTURES_REQUIRED strip_db)
set_tests_properties(cli.render_database PROPERTIES FIXTURES_SETUP strip_raw_image)
set_tests_properties(cli.render_database_near_model PROPERTIES FIXTURES_REQUIRED strip_raw_image)


# btfx acquire end to end on the small rig: synth -> acquire (with the truth) -> the database compresses;
# the same bytes for 1 and 2 threads; a missing capture and an unreadable image are input errors (exit 2,
# the file named) that leave no database.
btfx_cli_test(acquire_help RC 0 STDOUT "Usage:" ARGS acquire --help)
btfx_cli_test(acquire_make_capture RC 0 ARGS synth postbox -o ${scratch}/acq --rig small --size 96 96 --triangles 1500 --truth-views 1)
btfx_cli_test(acquire_small RC 0 STDOUT "truth: texture RMS"
              ARGS acquire ${scratch}/acq -o ${scratch}/acq.btfdb --truth ${scratch}/acq-truth --polygons 600
                   --texels-per-edge 4 --hull-resolution 64 --threads 2)
# A capture set is the same bytes whatever the thread count.
btfx_cli_test(synth_one_thread RC 0 ARGS synth postbox -o ${scratch}/acq1 --rig small --size 96 96 --triangles 1500 --truth-views 1 --threads 1)
set_tests_properties(cli.synth_one_thread PROPERTIES FIXTURES_SETUP acq_capture_1)
add_test(NAME cli.synth_same_bytes_any_threads COMMAND diff -r ${scratch}/acq ${scratch}/acq1)
set_tests_properties(cli.synth_same_bytes_any_threads PROPERTIES LABELS cpu FIXTURES_REQUIRED "acq_capture;acq_capture_1")
btfx_cli_test(acquire_small_one_thread RC 0 ARGS acquire ${scratch}/acq -o ${scratch}/acq1.btfdb --polygons 600
                   --texels-per-edge 4 --hull-resolution 64 --threads 1)
add_test(NAME cli.acquire_same_bytes_any_threads COMMAND ${CMAKE_COMMAND} -E compare_files ${scratch}/acq.btfdb ${scratch}/acq1.btfdb)
add_test(NAME cli.acquire_mesh_beside_database COMMAND ${CMAKE_COMMAND} -E compare_files ${scratch}/acq.btfdb.ply ${scratch}/acq1.btfdb.ply)
btfx_cli_test(acquire_compress RC 0 STDOUT "polygons x 3 channels" ARGS compress ${scratch}/acq.btfdb -o ${scratch}/acq.btfm --method tpe3)
set_tests_properties(cli.acquire_same_bytes_any_threads cli.acquire_mesh_beside_database PROPERTIES LABELS cpu)
set_tests_properties(cli.acquire_make_capture PROPERTIES FIXTURES_SETUP acq_capture)
set_tests_properties(cli.acquire_small cli.acquire_small_one_thread PROPERTIES FIXTURES_REQUIRED acq_capture FIXTURES_SETUP acq_db)
set_tests_properties(cli.acquire_same_bytes_any_threads cli.acquire_mesh_beside_database cli.acquire_compress PROPERTIES FIXTURES_REQUIRED acq_db)
btfx_cli_test(acquire_missing_capture RC 2 STDERR "no-such-capture" ARGS acquire ${scratch}/no-such-capture -o ${scratch}/x.btfdb)
add_test(NAME cli.acquire_make_corrupt_capture
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${scratch}/acq -DTARGET=${scratch}/acq-corrupt -DIMAGE=images/a01_b00_g02_d00.png
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/corrupt_capture.cmake)
btfx_cli_test(acquire_corrupt_image RC 2 STDERR "a01_b00_g02_d00\\.png"
              ARGS acquire ${scratch}/acq-corrupt -o ${scratch}/corrupt.btfdb --polygons 600 --texels-per-edge 4)
add_test(NAME cli.acquire_corrupt_left_nothing
         COMMAND ${CMAKE_COMMAND} -DABSENT=${scratch}/corrupt.btfdb -DABSENT2=${scratch}/corrupt.btfdb.ply -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_absent.cmake)
set_tests_properties(cli.acquire_make_corrupt_capture cli.acquire_corrupt_left_nothing PROPERTIES LABELS cpu)
set_tests_properties(cli.acquire_make_corrupt_capture PROPERTIES FIXTURES_REQUIRED acq_capture FIXTURES_SETUP acq_corrupt)
set_tests_properties(cli.acquire_corrupt_image PROPERTIES FIXTURES_REQUIRED acq_corrupt FIXTURES_SETUP acq_corrupt_run)
set_tests_properties(cli.acquire_corrupt_left_nothing PROPERTIES FIXTURES_REQUIRED acq_corrupt_run)

# The engine against the virtual platform's ground truth, on the small-rig post box acquired and
# compressed above (600 polygons of 10 texels, 96x96 images, a lattice 90 degrees apart):
# re-rendering a captured condition (lattice_0) and a novel one (novel_0) over a transparent background,
# compared where the model covers the frame with the noise-free image (measured 27.3 dB and 15.3 dB: the
# novel condition lies between lattice samples 90 degrees apart, so a rim highlight is lost; the bounds
# sit 2 dB below); the factored path against the decode path drawn opaque (the factored path ignores
# alpha); alpha on against off: they differ only on the contour.
set_tests_properties(cli.acquire_compress PROPERTIES FIXTURES_SETUP acq_model)
foreach(view lattice_0 novel_0)
  btfx_cli_test(render_acquired_${view} RC 0 STDOUT "rendered" LABELS gpu
                ARGS render ${scratch}/acq-truth/views/${view}.json --model ${scratch}/acq.btfm --transparent
                     -o ${scratch}/acq_${view}.png --validate)
  btfx_cli_test(render_acquired_opaque_${view} RC 0 STDOUT "rendered" LABELS gpu
                ARGS render ${scratch}/acq-truth/views/${view}.json --model ${scratch}/acq.btfm --transparent --no-alpha
                     -o ${scratch}/acq_${view}_opaque.png --validate)
  btfx_cli_test(render_acquired_factored_${view} RC 0 STDOUT "factored path" LABELS gpu
                ARGS render ${scratch}/acq-truth/views/${view}.json --model ${scratch}/acq.btfm --transparent --path factored
                     -o ${scratch}/acq_${view}_factored.png --validate)
  set_tests_properties(cli.render_acquired_${view} cli.render_acquired_opaque_${view} cli.render_acquired_factored_${view}
                       PROPERTIES FIXTURES_REQUIRED acq_model FIXTURES_SETUP acq_render_${view})
  btfx_cli_test(render_acquired_factored_matches_${view} RC 0 STDOUT "pass"
                ARGS diff ${scratch}/acq_${view}_factored.png ${scratch}/acq_${view}_opaque.png --tolerance 1)
  btfx_cli_test(render_acquired_alpha_changes_${view} RC 1 STDOUT "FAIL"
                ARGS diff ${scratch}/acq_${view}.png ${scratch}/acq_${view}_opaque.png --tolerance 0 --max-failing 0)
  btfx_cli_test(render_acquired_alpha_only_contour_${view} RC 0 STDOUT "pass"
                ARGS diff ${scratch}/acq_${view}.png ${scratch}/acq_${view}_opaque.png --tolerance 1 --max-failing 0.05)
  set_tests_properties(cli.render_acquired_factored_matches_${view} cli.render_acquired_alpha_changes_${view}
                       cli.render_acquired_alpha_only_contour_${view} PROPERTIES FIXTURES_REQUIRED acq_render_${view})
endforeach()
btfx_cli_test(render_acquired_lattice_vs_truth RC 0 STDOUT "pass"
              ARGS diff ${scratch}/acq_lattice_0.png ${scratch}/acq-truth/views/lattice_0.png --covered --min-psnr 25
                   --tolerance 255 --max-failing 1)
btfx_cli_test(render_acquired_novel_vs_truth RC 0 STDOUT "pass"
              ARGS diff ${scratch}/acq_novel_0.png ${scratch}/acq-truth/views/novel_0.png --covered --min-psnr 13
                   --tolerance 255 --max-failing 1)
# The fidelity benchmark on the same model and truth (one view of each kind): the captured group must keep
# its PSNR (28.1 dB when this test was written; the bound sits 2 dB below), worst frames written.
# The small rig's regression check (issue 14 item 5): the captured conditions at >= 26 dB (28.1 dB in
# session 9), and the model within 0.6 dB of the raw database it was compressed from there (0.28 dB).
btfx_cli_test(bench_fidelity_small RC 0 LABELS gpu
              STDOUT "captured +1 +[0-9.]+ +0\\.[0-9]+.*view off +1 .*light off +1 .*both off +2 .*off lattice +4 .*against .*acq\\.btfdb.*captured +1 +[0-9.]+ +[0-9.]+ +-?[0-9.]+"
              ARGS bench fidelity ${scratch}/acq-truth ${scratch}/acq.btfm --min-captured-psnr 26
                   --reference ${scratch}/acq.btfdb --max-compression-cost 0.6
                   -o ${scratch}/fidelity-worst --csv ${scratch}/fidelity.csv --validate)
set_tests_properties(cli.bench_fidelity_small PROPERTIES FIXTURES_REQUIRED "acq_model;acq_db")
btfx_cli_test(bench_fidelity_cost_needs_reference RC 2 STDERR "--max-compression-cost: needs --reference"
              ARGS bench fidelity ${scratch}/acq-truth ${scratch}/acq.btfm --max-compression-cost 0.6)
btfx_cli_test(bench_fidelity_not_truth RC 2 STDERR "acq/truth\\.json: cannot open"
              ARGS bench fidelity ${scratch}/acq ${scratch}/acq.btfm)
set_tests_properties(cli.bench_fidelity_not_truth PROPERTIES FIXTURES_REQUIRED acq_model)
set_tests_properties(cli.render_acquired_lattice_vs_truth PROPERTIES FIXTURES_REQUIRED acq_render_lattice_0)
set_tests_properties(cli.render_acquired_novel_vs_truth PROPERTIES FIXTURES_REQUIRED acq_render_novel_0)

# Faults leave nothing behind (base/temporary.h): a signal at a named stage (BTFX_FAULT, deterministic), a
# file-size limit (SIGXFSZ ignored, EFBIG reported naming the output), a folder that refuses new files, and
# temporaries of a killed run (a process that is gone), which the next run on the same output removes.
function(btfx_fault_test name)
  cmake_parse_arguments(ARG "" "RC;STDERR;FAULT;FILE_LIMIT_KB;FIXTURES;LABELS" "ARGS;STALE" ${ARGN})
  set(defs -DEXPECT_RC=${ARG_RC} "-DEXPECT_STDERR=${ARG_STDERR}" -DDIR=${scratch}/fault-${name})
  if(ARG_FAULT)
    list(APPEND defs -DFAULT=${ARG_FAULT})
  endif()
  if(ARG_FILE_LIMIT_KB)
    list(APPEND defs -DFILE_LIMIT_KB=${ARG_FILE_LIMIT_KB})
  endif()
  if(ARG_STALE)
    string(REPLACE ";" "|" stale "${ARG_STALE}")
    list(APPEND defs "-DSTALE=${stale}")
  endif()
  string(REPLACE ";" "|" args "$<TARGET_FILE:btfx>;${ARG_ARGS}")
  add_test(NAME cli.fault_${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${args}" ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_fault.cmake)
  if(NOT ARG_LABELS)
    set(ARG_LABELS cpu)
  endif()
  set_tests_properties(cli.fault_${name} PROPERTIES LABELS "${ARG_LABELS}" FIXTURES_REQUIRED "${ARG_FIXTURES}"
                       ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
endfunction()
btfx_fault_test(compress_sigterm RC 143 FAULT write=TERM FIXTURES cz_db
                STDERR "btfx: interrupted by SIGTERM: not written: out\\.btfm \\(temporaries removed\\)"
                ARGS compress ${scratch}/cz.btfdb -o out.btfm)
btfx_fault_test(compress_sigint_before_writing RC 130 FAULT polygon=INT FIXTURES cz_db
                STDERR "btfx: interrupted by SIGINT" ARGS compress ${scratch}/cz.btfdb -o out.btfm)
btfx_fault_test(compress_file_limit RC 1 FILE_LIMIT_KB 16 FIXTURES cz_db
                STDERR "btfx: error: out\\.btfm: cannot write: File too large \\(nothing written\\)"
                ARGS compress ${scratch}/cz.btfdb -o out.btfm)
btfx_fault_test(compress_removes_a_killed_runs_temporary RC 1 FILE_LIMIT_KB 16 FIXTURES cz_db STALE out.tmp-2000000000-0.btfm
                STDERR "out\\.btfm: cannot write" ARGS compress ${scratch}/cz.btfdb -o out.btfm)
btfx_fault_test(synth_sighup RC 129 FAULT write=HUP
                STDERR "btfx: interrupted by SIGHUP: not written: cap, cap-truth \\(temporaries removed\\)"
                STALE cap.tmp-2000000000-3
                ARGS synth postbox -o cap --rig small --size 48 48 --triangles 500 --truth-views 1)
btfx_fault_test(acquire_sigterm RC 143 FAULT write=TERM FIXTURES acq_capture
                STDERR "btfx: interrupted by SIGTERM: not written: db\\.btfdb" STALE db.tmp-2000000000-0.btfdb db.btfdb.tmp-2000000000-1.ply
                ARGS acquire ${scratch}/acq -o db.btfdb --polygons 100)
btfx_fault_test(acquire_file_limit RC 1 FILE_LIMIT_KB 64 FIXTURES acq_capture
                STDERR "btfx: error: db\\.btfdb: cannot write: File too large" ARGS acquire ${scratch}/acq -o db.btfdb --polygons 100)
btfx_fault_test(render_sigint RC 130 FAULT write=INT FIXTURES strip_model LABELS gpu
                STDERR "btfx: interrupted by SIGINT: not written: out\\.png"
                ARGS render ${PROJECT_SOURCE_DIR}/scenes/synthetic_strip.json --model ${scratch}/strip.btfm -o out.png)
btfx_fault_test(render_file_limit RC 1 FILE_LIMIT_KB 1 FIXTURES strip_model LABELS gpu
                STDERR "btfx: error: out\\.png: cannot write PNG"
                ARGS render ${PROJECT_SOURCE_DIR}/scenes/synthetic_strip.json --model ${scratch}/strip.btfm -o out.png)
# A folder that refuses new files (sysfs refuses even root, who ignores permission bits): exit 1 naming the output.
btfx_cli_test(compress_unwritable_folder RC 1 STDERR "btfx-test\\.btfm: cannot create a file beside it: (Permission denied|Read-only)"
              ARGS compress ${scratch}/cz.btfdb -o /sys/btfx-test.btfm)
set_tests_properties(cli.compress_unwritable_folder PROPERTIES FIXTURES_REQUIRED cz_db)
# Device out of memory (a 16384 x 16384 target is 4 GiB, twice lavapipe's largest allocation): exit 1 naming the size.
string(REGEX REPLACE "\"image_size\": \\[[0-9]+, *[0-9]+\\]" "\"image_size\": [16384, 16384]" huge_scene "${strip_scene_text}")
file(WRITE ${scratch}/huge_scene.json "${huge_scene}")
btfx_cli_test(render_out_of_device_memory RC 1 LABELS gpu
              STDERR "btfx: error: out of device memory: 4096\\.0 MiB asked for a 16384 x 16384 image"
              ARGS render ${scratch}/huge_scene.json --model ${scratch}/strip.btfm -o ${scratch}/huge.png)
set_tests_properties(cli.render_out_of_device_memory PROPERTIES FIXTURES_REQUIRED strip_model)

# Every choice of every enumerated option that --help offers, on tiny inputs (tests/cli/every_option.sh):
# the bench's methods alone and in pairs, compress's methods x colour spaces x missing modes x refine,
# render's paths x alpha x transparency on a model and a database, bench render's path lists, synth's
# objects x rigs.
btfx_cli_test(every_option_make_db RC 0 ARGS bench compress --grid small --polygons 1 --alpha 1 --write-db ${scratch}/every.btfdb)
set_tests_properties(cli.every_option_make_db PROPERTIES FIXTURES_SETUP every_db)
# (Pairs of the bench's methods run in process, tests/bench/table2_bench_tests.cpp; `every_option.sh btfx
# DIR bench-compress-pairs` runs them through the command by hand.)
foreach(group bench-compress-alone compress render synth)
  set(inputs)
  if(group STREQUAL compress)
    set(inputs ${scratch}/every.btfdb)
  elseif(group STREQUAL render)
    set(inputs ${PROJECT_SOURCE_DIR}/scenes/synthetic_strip.json ${scratch}/strip.btfm ${scratch}/strip.btfdb)
  endif()
  add_test(NAME cli.every_option.${group}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/every_option.sh $<TARGET_FILE:btfx> ${scratch}/every-${group} ${group} ${inputs})
  set_tests_properties(cli.every_option.${group} PROPERTIES LABELS cpu ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
endforeach()
set_tests_properties(cli.every_option.compress PROPERTIES FIXTURES_REQUIRED every_db)
set_tests_properties(cli.every_option.render PROPERTIES LABELS gpu FIXTURES_REQUIRED "strip_model;strip_db")

# Vulkan under stress: every device allocation of a render failed in turn (the first ones at start-up,
# the last ones inside the frame) ends the run cleanly (the decode path; the factored path's allocations
# are the same objects but its coefficient buffers: `failing_allocations.sh` runs it by hand).
# Synchronisation validation (BTFX_VALIDATION=sync) is on for the renders, database renders and bench
# render of every_option.render, the window's frames in flight and the demo. GPU-assisted validation
# crashes inside Debian's validation layer 1.3.239 when it instruments decode_model.comp, so it is not
# enabled; BTFX_VALIDATION=gpu turns it on by hand.
foreach(path decode)
  add_test(NAME cli.render_failing_allocations_${path}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/failing_allocations.sh ${scratch}/failing-${path}.png $<TARGET_FILE:btfx>
                   render ${PROJECT_SOURCE_DIR}/scenes/synthetic_strip.json --model ${scratch}/strip.btfm --path ${path} --validate)
  set_tests_properties(cli.render_failing_allocations_${path} PROPERTIES LABELS gpu FIXTURES_REQUIRED strip_model
                       ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
endforeach()
set_property(TEST cli.every_option.render cli.view_under_xvfb cli.demo cli.render_strip APPEND PROPERTY ENVIRONMENT BTFX_VALIDATION=sync)
# Scenes (scene/, scenes/README.md) composed around the demo's post box model: golden images at two
# frames of an animated scene (orbiting camera, moving light, turning turntable, CG table and ball),
# and equalities the composition must keep: the object and camera moved together, a rotation about y
# against the turntable, two half-intensity lights against one (the BTF is linear in the light).
file(COPY ${CMAKE_CURRENT_SOURCE_DIR}/scenes/ DESTINATION ${scratch}/scenes)
set_tests_properties(cli.demo PROPERTIES FIXTURES_SETUP demo_model)
btfx_cli_test(scene_table RC 0 STDOUT "rendered 2 frames" LABELS gpu
              ARGS render ${scratch}/scenes/table.json --frames 2 -o ${scratch}/scene_table --validate)
foreach(frame 0000 0001)
  btfx_cli_test(scene_table_${frame}_matches RC 0 STDOUT "pass"
                ARGS diff ${scratch}/scene_table/frame_${frame}.png ${PROJECT_SOURCE_DIR}/tests/references/scene_table_${frame}.png)
  set_tests_properties(cli.scene_table_${frame}_matches PROPERTIES FIXTURES_REQUIRED scene_table_frames)
endforeach()
set_tests_properties(cli.scene_table PROPERTIES FIXTURES_REQUIRED demo_model FIXTURES_SETUP scene_table_frames)
foreach(variant still still_translated still_rotated still_two_half_lights still_second_light)
  btfx_cli_test(scene_${variant} RC 0 STDOUT "rendered" LABELS gpu
                ARGS render ${scratch}/scenes/${variant}.json -o ${scratch}/scene_${variant}.png --validate)
  set_tests_properties(cli.scene_${variant} PROPERTIES FIXTURES_REQUIRED demo_model FIXTURES_SETUP scene_${variant})
endforeach()
foreach(variant still_translated still_rotated still_two_half_lights)
  btfx_cli_test(scene_${variant}_same RC 0 STDOUT "pass" ARGS diff ${scratch}/scene_${variant}.png ${scratch}/scene_still.png)
  set_tests_properties(cli.scene_${variant}_same PROPERTIES FIXTURES_REQUIRED "scene_${variant};scene_still")
endforeach()
btfx_cli_test(scene_still_second_light_differs RC 1 STDOUT "FAIL" ARGS diff ${scratch}/scene_still_second_light.png ${scratch}/scene_still.png)
set_tests_properties(cli.scene_still_second_light_differs PROPERTIES FIXTURES_REQUIRED "scene_still_second_light;scene_still")
# The shipped scenes (scenes/*.json, version 2) render as they are beside the models `btfx demo --object
# postbox,can,bear` makes (the can and the bear by a second demo run beside the first, on the other core),
# each at two times of its animation, small, against golden images; postbox_table also at its own size
# for the viewer below.
btfx_cli_test(demo_objects RC 0 STDOUT "render bear at novel_0.*PSNR" LABELS gpu
              ARGS demo --validate --size 192 144 --polygons 2 --mesh-polygons 300 --object can,bear --objects-only
                   -o ${scratch}/demo-objects)
set_tests_properties(cli.demo_objects PROPERTIES FIXTURES_SETUP demo_objects)
# The two demo runs are the longest tests and many wait on them: start them first, side by side (a fresh
# clone has no CTestCostData.txt to order by).
set_tests_properties(cli.demo cli.demo_objects PROPERTIES COST 10000)
file(GLOB shipped_scenes ${PROJECT_SOURCE_DIR}/scenes/*.json)
list(FILTER shipped_scenes EXCLUDE REGEX "synthetic_strip")
file(COPY ${shipped_scenes} ${PROJECT_SOURCE_DIR}/scenes/assets DESTINATION ${scratch}/shipped/scenes)
file(MAKE_DIRECTORY ${scratch}/shipped/btfx-demo)
add_test(NAME cli.scenes_shipped_model
         COMMAND ${CMAKE_COMMAND} -E copy ${scratch}/demo/post.btfm ${scratch}/demo-objects/can.btfm ${scratch}/demo-objects/bear.btfm
                 ${scratch}/shipped/btfx-demo/)
set_tests_properties(cli.scenes_shipped_model PROPERTIES LABELS cpu FIXTURES_REQUIRED "demo_model;demo_objects"
                     FIXTURES_SETUP shipped_model)
foreach(path ${shipped_scenes})
  get_filename_component(name ${path} NAME_WE)
  file(READ ${path} text)
  string(JSON width GET "${text}" image_size 0)
  string(JSON height GET "${text}" image_size 1)
  math(EXPR height "160 * ${height} / ${width}") # 160 pixels wide, the scene's aspect
  btfx_cli_test(scenes_${name} RC 0 STDOUT "rendered 2 frames" LABELS gpu
                ARGS render ${scratch}/shipped/scenes/${name}.json --size 160 ${height} --frames 2 --start 1 --step 4
                     -o ${scratch}/shipped/${name} --validate)
  set_tests_properties(cli.scenes_${name} PROPERTIES FIXTURES_REQUIRED shipped_model FIXTURES_SETUP shipped_${name})
  foreach(frame 0000 0001)
    btfx_cli_test(scenes_${name}_${frame}_matches RC 0 STDOUT "pass"
                  ARGS diff ${scratch}/shipped/${name}/frame_${frame}.png ${PROJECT_SOURCE_DIR}/tests/references/scenes_${name}_${frame}.png)
    set_tests_properties(cli.scenes_${name}_${frame}_matches PROPERTIES FIXTURES_REQUIRED shipped_${name})
  endforeach()
endforeach()
btfx_cli_test(scenes_postbox_table_full RC 0 STDOUT "rendered" LABELS gpu
              ARGS render ${scratch}/shipped/scenes/postbox_table.json --time 1.5 -o ${scratch}/shipped/postbox_table.png --validate)
set_tests_properties(cli.scenes_postbox_table_full PROPERTIES FIXTURES_REQUIRED shipped_model FIXTURES_SETUP shipped_postbox_table_full)
# The viewer plays a shipped scene under Xvfb with frames in flight (synchronisation validation on) and,
# stepped to the time the headless render above was made at, shows the same picture: to within one
# 8-bit code, since it draws in the window's 8-bit sRGB format where btfx render rounds a float frame once.
add_test(NAME cli.view_scene_under_xvfb
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=${XVFB_RUN}|-a|$<TARGET_FILE:btfx>|view|${scratch}/shipped/scenes/postbox_table.json|--validate|--frames|4|--step|0.5|--screenshot|${scratch}/shipped/view_postbox_table.png"
                 -DEXPECT_RC=0 "-DEXPECT_STDOUT=4 frames in" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set_tests_properties(cli.view_scene_under_xvfb PROPERTIES LABELS "gpu;window" ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;BTFX_VALIDATION=sync"
                     FIXTURES_REQUIRED shipped_model FIXTURES_SETUP view_screenshot)
btfx_cli_test(view_scene_matches_render RC 0 STDOUT "pass"
              ARGS diff ${scratch}/shipped/view_postbox_table.png ${scratch}/shipped/postbox_table.png --tolerance 1 --max-failing 0)
set_tests_properties(cli.view_scene_matches_render PROPERTIES FIXTURES_REQUIRED "view_screenshot;shipped_postbox_table_full")
# A scripted run (tests/cli/view/switches.json, scenes/README.md "View scripts") of the same scene at
# 160 x 90 under Xvfb with synchronisation validation: the keys, drags and wheel go through the viewer's
# input handler as the window's do. Its screenshots match references (the paused frame the headless
# render's golden image at the same time), and each switch (alpha, camera, a step, the mouse's orbit /
# pan / zoom, the path, the light drag) changes the picture from the paused frame, while switching alpha
# off and on again gives it back. The window is resized at the end: the frame renders at the new size.
set(view_script_dir ${scratch}/view-script)
file(MAKE_DIRECTORY ${view_script_dir})
add_test(NAME cli.view_script_clean COMMAND ${CMAKE_COMMAND} -E rm -f ${view_script_dir}/base.png ${view_script_dir}/base_again.png
         ${view_script_dir}/alpha.png ${view_script_dir}/camera.png ${view_script_dir}/step.png ${view_script_dir}/mouse.png
         ${view_script_dir}/path.png ${view_script_dir}/light.png ${view_script_dir}/resized.png)
set_tests_properties(cli.view_script_clean PROPERTIES LABELS cpu FIXTURES_SETUP view_script_clean)
add_test(NAME cli.view_script_under_xvfb
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=${XVFB_RUN}|-a|$<TARGET_FILE:btfx>|view|${scratch}/shipped/scenes/postbox_table.json|--validate|--size|160|90|--script|${CMAKE_CURRENT_SOURCE_DIR}/view/switches.json"
                 -DEXPECT_RC=0
                 "-DEXPECT_STDOUT=alpha off.*camera front.*factored path.*decode path.*screenshot at [0-9.]+ s: resized\\.png.*title: .*textures decoded, cache [0-9]+/[0-9]+ textures, [0-9]+ polygons, [0-9.]+ MB [0-9.]+ terms tpe3, decode path.*.*10 frames in"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set_tests_properties(cli.view_script_under_xvfb PROPERTIES LABELS "gpu;window" WORKING_DIRECTORY ${view_script_dir}
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;BTFX_VALIDATION=sync"
                     FIXTURES_REQUIRED "shipped_model;view_script_clean" FIXTURES_SETUP view_script_shots)
btfx_cli_test(view_script_base_matches_render RC 0 STDOUT "pass"
              ARGS diff ${view_script_dir}/base.png ${PROJECT_SOURCE_DIR}/tests/references/scenes_postbox_table_0000.png)
btfx_cli_test(view_script_alpha_back_same RC 0 STDOUT "pass" ARGS diff ${view_script_dir}/base_again.png ${view_script_dir}/base.png)
# The factored path draws the decode path's picture, opaque: with alpha off, exactly.
btfx_cli_test(view_script_path_is_decode_opaque RC 0 STDOUT "pass"
              ARGS diff ${view_script_dir}/path.png ${view_script_dir}/alpha.png --tolerance 0 --max-failing 0)
set_tests_properties(cli.view_script_base_matches_render cli.view_script_alpha_back_same cli.view_script_path_is_decode_opaque
                     PROPERTIES FIXTURES_REQUIRED view_script_shots)
# (path.png needs no reference of its own: it equals alpha.png, which has one.)
foreach(shot alpha camera step mouse light resized)
  btfx_cli_test(view_script_${shot}_matches RC 0 STDOUT "pass"
                ARGS diff ${view_script_dir}/${shot}.png ${PROJECT_SOURCE_DIR}/tests/references/view_script_${shot}.png)
  set_tests_properties(cli.view_script_${shot}_matches PROPERTIES FIXTURES_REQUIRED view_script_shots)
endforeach()
foreach(shot alpha camera step mouse path light)
  btfx_cli_test(view_script_${shot}_changes_picture RC 1 STDOUT "FAIL" ARGS diff ${view_script_dir}/${shot}.png ${view_script_dir}/base.png)
  set_tests_properties(cli.view_script_${shot}_changes_picture PROPERTIES FIXTURES_REQUIRED view_script_shots)
endforeach()
# A bad script is refused before any window opens (no display needed): exit 2, the file and the key named.
file(WRITE ${scratch}/view_bad_script.json "{\"events\": [{\"frame\": 0, \"kees\": [\"a\"]}]}")
btfx_cli_test(view_script_unknown_key RC 2 STDERR "view_bad_script\\.json: events\\[0\\]\\.kees: unknown key \\(did you mean \"keys\"\\?\\)"
              ARGS view ${PROJECT_SOURCE_DIR}/scenes/postbox_table.json --script ${scratch}/view_bad_script.json)
btfx_cli_test(view_script_missing RC 2 STDERR "no-such-script\\.json: cannot open the file"
              ARGS view ${PROJECT_SOURCE_DIR}/scenes/postbox_table.json --script ${scratch}/no-such-script.json)
# A model alone: orbited, framed by its bounds (4 frames, 64 x 36, synchronisation validation on), drawn in
# RGBA32F and blitted to the window with conversion (--float-frame).
add_test(NAME cli.view_model_under_xvfb
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=${XVFB_RUN}|-a|$<TARGET_FILE:btfx>|view|${scratch}/demo/post.btfm|--validate|--float-frame|--size|64|36|--frames|4|--step|2|--frame-times|${scratch}/view_model_times.csv"
                 -DEXPECT_RC=0 "-DEXPECT_STDOUT=title: .*post\\.btfm: .*300 polygons, [0-9.]+ MB [0-9.]+ terms.*4 frames in"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set_tests_properties(cli.view_model_under_xvfb PROPERTIES LABELS "gpu;window" FIXTURES_REQUIRED demo_model
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;BTFX_VALIDATION=sync" FIXTURES_SETUP view_model_times)
# --frame-times: a row a frame (its lines joined by / for the check), the scene advancing by --step.
add_test(NAME cli.view_model_frame_times
         COMMAND ${CMAKE_COMMAND} -DFILE=${scratch}/view_model_times.csv
                 "-DMATCH=^frame,ms,scene_s/0,[0-9.]+,0\\.0+/1,[0-9.]+,2\\.0+/2,[0-9.]+,4\\.0+/3,[0-9.]+,6\\.0+/$"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_file.cmake)
set_tests_properties(cli.view_model_frame_times PROPERTIES LABELS cpu FIXTURES_REQUIRED view_model_times)
btfx_cli_test(view_not_a_scene_or_model RC 2 STDERR "view_bad_script\\.json\\.txt: expected a scene \\(\\.json\\), a compressed model"
              ARGS view ${scratch}/view_bad_script.json.txt)
file(WRITE ${scratch}/view_bad_script.json.txt "")
btfx_cli_test(view_script_without_scene RC 2 STDERR "--script: a script drives a scene"
              ARGS view --script ${PROJECT_SOURCE_DIR}/tests/cli/view/switches.json)
btfx_cli_test(bench_render_scene RC 0 STDOUT "playing: the scene takes [0-9.]+x the frame time of its captured objects alone" LABELS gpu
              ARGS bench render ${scratch}/shipped/scenes/postbox_table.json --size 64 48 --frames 1 --warmup 0 --paths decode,factored
                   --validate)
set_tests_properties(cli.bench_render_scene PROPERTIES FIXTURES_REQUIRED shipped_model)
# A sequence as EXR (colour and depth) and as a video, 64 x 36; a video the format cannot take is refused.
btfx_cli_test(scene_exr_video RC 0 STDOUT "wrote 2 frames at 1 fps" LABELS gpu
              ARGS render ${scratch}/scenes/table.json --size 64 36 --frames 2 --format exr --video ${scratch}/scene_video.avi
                   -o ${scratch}/scene_exr --validate)
btfx_cli_test(scene_video_bad_extension RC 2 STDERR "scene_video.gif: a video is written as .mp4, .mkv or .avi"
              ARGS render ${scratch}/scenes/table.json --size 64 36 --frames 1 --video ${scratch}/scene_video.gif -o ${scratch}/scene_gif)
set_tests_properties(cli.scene_exr_video cli.scene_video_bad_extension PROPERTIES FIXTURES_REQUIRED demo_model)
btfx_cli_test(scene_unknown_camera RC 2 STDERR "no camera named \"side\"; the scene has: orbit"
              ARGS render ${scratch}/scenes/table.json --camera side -o ${scratch}/scene_nothing.png)
set_tests_properties(cli.scene_unknown_camera PROPERTIES FIXTURES_REQUIRED demo_model)


# btfx bench report (issue 16): the quick run as a smoke check, not a timing. The command checks the report
# it wrote (every file there, every CSV row filled with finite numbers, every plot a PNG, report.md's plots
# present) and exits 1 otherwise. Its rows: the 11 default methods x 5 thresholds on the sweep's polygons and
# the 11 on all of them; 11 models x 2 paths x 2 cameras x 2 sizes timed; 4 plots.
btfx_cli_test(bench_report_quick RC 0 LABELS gpu
              STDOUT "tpe3 +x1 .*dB vs database.*report\\.md: 66 compression rows, 88 timing rows, [0-9]+ error rows, 4 plots"
              ARGS bench report --quick -o ${scratch}/report --validate)
# About 3 min under the CI build's sanitizers: started early, beside the demos, not last.
set_tests_properties(cli.bench_report_quick PROPERTIES COST 5000)
btfx_cli_test(bench_report_no_truth RC 2 STDERR "view-truth/truth\\.json: the capture's ground truth is missing"
              ARGS bench report --capture ${CMAKE_CURRENT_SOURCE_DIR}/view -o ${scratch}/report-no-truth)
btfx_cli_test(bench_report_bad_method RC 2 STDERR "--methods: unknown method tpe5"
              ARGS bench report --quick --methods tpe3,tpe5 -o ${scratch}/report-bad-method)
