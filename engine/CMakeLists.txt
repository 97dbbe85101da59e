# The engine: plain C++20, no Qt. One static library per folder (augmap_engine_<folder>), each
# linking only the folders it is declared to depend on (docs/architecture.md, "engine layers").
#
# Layering is enforced by include paths, not by convention: a folder's public headers are
# reachable only through its own generated include tree,
#   <build>/engine-include/<folder>/<folder>/<header>.h  (symbolic links to engine/<folder>/),
# which is a PUBLIC include directory of augmap_engine_<folder> only. A folder's sources thus
# see their own public headers and those of the folders they depend on (CMake's transitive
# usage requirements), and `#include "pipeline/..."` from a lower folder does not compile.
# engine/ itself is on no include path. A folder's internal headers (augmap_engine_internal
# below) are not linked into the tree: only the folder's own sources reach them, by their file
# name (a quoted include relative to the including file). tests/layering checks both.
#
# augmap_engine is the umbrella everything outside the engine links: all folders.

# What every folder's code may use: the compiler mode, Eigen and nlohmann-json in headers, and
# the map size limit (grid/map_limits.h).
add_library(augmap_engine_base INTERFACE)
target_compile_features(augmap_engine_base INTERFACE cxx_std_20)
target_link_libraries(augmap_engine_base INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json)
# The most cells any map may hold (grid/map_limits.h): raise it for maps beyond 10000 x 10000.
set(AUGMAP_MAX_MAP_CELLS 100000000 CACHE STRING "Largest map augmap accepts or grows to, in cells")
target_compile_definitions(augmap_engine_base INTERFACE AUGMAP_MAX_MAP_CELLS=${AUGMAP_MAX_MAP_CELLS})

set(AUGMAP_ENGINE_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/engine-include)
set(AUGMAP_ENGINE_LAYERS "")

# augmap_engine_layer(<folder> [DEPENDS <folder>...]): the target augmap_engine_<folder>, its
# include tree, and a PUBLIC link to each folder it depends on. The folder's CMakeLists adds
# its sources (headers included) to the target.
function(augmap_engine_layer name)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "DEPENDS")
    set(target augmap_engine_${name})
    add_library(${target} STATIC)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON
        AUGMAP_LAYER_DEPENDS "${arg_DEPENDS}")
    target_include_directories(${target} PUBLIC ${AUGMAP_ENGINE_INCLUDE_ROOT}/${name})
    foreach(dep IN LISTS arg_DEPENDS)  # so the graph cannot have a cycle
        if(NOT dep IN_LIST AUGMAP_ENGINE_LAYERS)
            message(FATAL_ERROR "engine/${name} depends on ${dep}, which is not a layer below it")
        endif()
    endforeach()
    list(TRANSFORM arg_DEPENDS PREPEND augmap_engine_ OUTPUT_VARIABLE dep_targets)
    target_link_libraries(${target} PUBLIC augmap_engine_base ${dep_targets}
        PRIVATE augmap_warnings)
    set(layers ${AUGMAP_ENGINE_LAYERS} ${name})
    set(AUGMAP_ENGINE_LAYERS ${layers} PARENT_SCOPE)
endfunction()

# augmap_engine_internal(<folder> <header>...): headers (paths inside engine/<folder>) that
# only the folder's own sources include; they stay out of the include tree.
function(augmap_engine_internal name)
    set_property(TARGET augmap_engine_${name} APPEND PROPERTY AUGMAP_INTERNAL_HEADERS ${ARGN})
endfunction()

# The include tree of one folder: a link to each header of its target's sources except the
# internal ones. Made afresh at every configure (a removed or renamed header leaves no link).
function(augmap_engine_include_tree name)
    set(target augmap_engine_${name})
    set(folder ${CMAKE_CURRENT_SOURCE_DIR}/${name})
    set(tree ${AUGMAP_ENGINE_INCLUDE_ROOT}/${name}/${name})
    file(REMOVE_RECURSE ${AUGMAP_ENGINE_INCLUDE_ROOT}/${name})
    get_target_property(sources ${target} SOURCES)
    get_target_property(internal ${target} AUGMAP_INTERNAL_HEADERS)
    if(NOT internal)
        set(internal "")
    endif()
    foreach(header IN LISTS internal)
        if(NOT EXISTS ${folder}/${header})
            message(FATAL_ERROR "engine/${name}: internal header ${header} does not exist")
        endif()
    endforeach()
    set(listed "")
    foreach(source IN LISTS sources)
        if(NOT source MATCHES "\\.h$")
            continue()
        endif()
        cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${folder} OUTPUT_VARIABLE absolute)
        cmake_path(RELATIVE_PATH absolute BASE_DIRECTORY ${folder} OUTPUT_VARIABLE relative)
        list(APPEND listed ${relative})
        if(relative IN_LIST internal)
            continue()
        endif()
        cmake_path(GET relative PARENT_PATH sub)
        file(MAKE_DIRECTORY ${tree}/${sub})
        file(CREATE_LINK ${absolute} ${tree}/${relative} SYMBOLIC)
    endforeach()
    # A header missing from the target's sources would be unreachable from everywhere.
    file(GLOB_RECURSE headers RELATIVE ${folder} ${folder}/*.h)
    foreach(header IN LISTS headers)
        if(NOT header IN_LIST listed)
            message(FATAL_ERROR "engine/${name}/${header} is not among augmap_engine_${name}'s "
                "sources (engine/${name}/CMakeLists.txt)")
        endif()
    endforeach()
endfunction()

# The layers, lowest first; a folder may depend only on folders above it in this list.
augmap_engine_layer(core)
augmap_engine_layer(grid)
augmap_engine_layer(merge DEPENDS grid)
augmap_engine_layer(slam DEPENDS core grid)
augmap_engine_layer(sim DEPENDS core grid)
augmap_engine_layer(sources DEPENDS core grid sim)
augmap_engine_layer(io DEPENDS core grid merge)
augmap_engine_layer(eval DEPENDS core grid)
augmap_engine_layer(edit DEPENDS core grid merge)
augmap_engine_layer(pipeline DEPENDS core grid merge slam sim sources edit)
augmap_engine_layer(rosbridge DEPENDS core grid sources)

foreach(layer IN LISTS AUGMAP_ENGINE_LAYERS)
    add_subdirectory(${layer})
    augmap_engine_include_tree(${layer})
endforeach()

add_library(augmap_engine INTERFACE)
list(TRANSFORM AUGMAP_ENGINE_LAYERS PREPEND augmap_engine_ OUTPUT_VARIABLE AUGMAP_ENGINE_TARGETS)
target_link_libraries(augmap_engine INTERFACE ${AUGMAP_ENGINE_TARGETS})
# For tests/layering (the declared graph) and tests/fuzz (instrumenting every folder).
set(AUGMAP_ENGINE_LAYERS ${AUGMAP_ENGINE_LAYERS} PARENT_SCOPE)
set(AUGMAP_ENGINE_TARGETS ${AUGMAP_ENGINE_TARGETS} PARENT_SCOPE)
set(AUGMAP_ENGINE_INCLUDE_ROOT ${AUGMAP_ENGINE_INCLUDE_ROOT} PARENT_SCOPE)
