# systemd unit, sysusers and tmpfiles snippets, the service's defaults file.
install(FILES jointd.service DESTINATION lib/systemd/system)
install(FILES jointd.sysusers DESTINATION lib/sysusers.d RENAME jointd.conf)
install(FILES jointd.tmpfiles DESTINATION lib/tmpfiles.d RENAME jointd.conf)
install(FILES jointd.default DESTINATION share/jointd RENAME jointd.default)
