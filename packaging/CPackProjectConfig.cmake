# Read by cpack once per generator (CPACK_PROJECT_CONFIG_FILE): per-generator settings.
if(CPACK_GENERATOR STREQUAL "TGZ")
    # The tarball is relocatable: augmap-<version>-Linux/{bin,share}; the apps find their
    # scenarios exe-relative, so it runs from wherever it is unpacked.
    set(CPACK_PACKAGING_INSTALL_PREFIX "")
endif()
