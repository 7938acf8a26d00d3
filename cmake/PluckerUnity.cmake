# plucker_unity_build(<target> [<batch size>]): compile <target>'s sources a batch at a time (8 by
# default) as one translation unit each. Most of a plucker source file's compile time is spent parsing
# the same headers again (Eigen, Ceres, CLI11, GoogleTest); batching shortens a cold build by about a
# third (docs/cli.md, "Reliability"). The files of one batch share a translation unit: two of them must not
# define the same name in their anonymous namespaces or as file-level statics (the compiler names any
# clash), and no file may rely on a macro or a using-directive of another. PLUCKER_UNITY_BUILD=OFF
# compiles file by file (one file's edit then recompiles only that file).
option(PLUCKER_UNITY_BUILD "Compile sources in batches (unity build)" ON)
function(plucker_unity_build target)
  set(batch 8)
  if(ARGC GREATER 1)
    set(batch ${ARGV1})
  endif()
  if(PLUCKER_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch})
  endif()
endfunction()
