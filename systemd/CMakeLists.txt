# systemd unit, sysusers and tmpfiles snippets, the service's defaults file. The unit, the
# tmpfiles snippet and the defaults file name installed paths (ExecStart=, EnvironmentFile=, the
# robot file's directory, Documentation=): they are filled in at install time (install_files.cmake)
# from the prefix that install really uses, so `cmake --install build` (/usr/local) and
# `cmake --install build --prefix /usr` both install a unit that runs what they installed.
include(GNUInstallDirs)
install(CODE "
  set(JOINTD_SYSTEMD_SOURCE_DIR \"${CMAKE_CURRENT_SOURCE_DIR}\")
  set(JOINTD_SYSTEMD_WORK_DIR \"${CMAKE_CURRENT_BINARY_DIR}/installed\")
  set(JOINTD_SYSCONFDIR \"${CMAKE_INSTALL_SYSCONFDIR}\")
  set(JOINTD_DOCDIR \"${CMAKE_INSTALL_DOCDIR}\")")
install(SCRIPT install_files.cmake)
install(FILES jointd.sysusers DESTINATION lib/sysusers.d RENAME jointd.conf)
