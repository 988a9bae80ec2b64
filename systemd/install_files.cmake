# Runs at `cmake --install` time (install(SCRIPT) in CMakeLists.txt), when CMAKE_INSTALL_PREFIX
# is the prefix of this install. GNU rules through GNUInstallDirs: prefix /usr gives
# /usr/bin/jointd and /etc (/etc/default/jointd, /etc/jointd/robot.yaml); /usr/local gives
# /usr/local/bin/jointd and /usr/local/etc; /opt/jointd gives /etc/opt/jointd.
set(CMAKE_INSTALL_LIBDIR lib)  # unused here; spares GNUInstallDirs a compiler check
set(CMAKE_INSTALL_SYSCONFDIR "${JOINTD_SYSCONFDIR}")
set(CMAKE_INSTALL_DOCDIR "${JOINTD_DOCDIR}")
include(GNUInstallDirs)
GNUInstallDirs_get_absolute_install_dir(JOINTD_FULL_SYSCONFDIR CMAKE_INSTALL_SYSCONFDIR SYSCONFDIR)
GNUInstallDirs_get_absolute_install_dir(JOINTD_FULL_DOCDIR CMAKE_INSTALL_DOCDIR DOCDIR)
set(JOINTD_BIN "${CMAKE_INSTALL_PREFIX}/bin/jointd")  # where daemon/CMakeLists.txt installs it
foreach(f jointd.service jointd.tmpfiles jointd.default)
  configure_file("${JOINTD_SYSTEMD_SOURCE_DIR}/${f}.in" "${JOINTD_SYSTEMD_WORK_DIR}/${f}" @ONLY)
endforeach()
file(INSTALL DESTINATION "${CMAKE_INSTALL_PREFIX}/lib/systemd/system" TYPE FILE
     FILES "${JOINTD_SYSTEMD_WORK_DIR}/jointd.service")
file(INSTALL DESTINATION "${CMAKE_INSTALL_PREFIX}/lib/tmpfiles.d" TYPE FILE RENAME jointd.conf
     FILES "${JOINTD_SYSTEMD_WORK_DIR}/jointd.tmpfiles")
file(INSTALL DESTINATION "${JOINTD_FULL_SYSCONFDIR}/default" TYPE FILE RENAME jointd
     FILES "${JOINTD_SYSTEMD_WORK_DIR}/jointd.default")
