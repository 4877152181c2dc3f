# The Debian packages (docs/packaging.md), one per install component:
#   autochroma      (firmware)  the robot's firmware and its service
#   autochroma-gs   (gs)        the ground station and autochroma-flash
#   autochroma-lab  (lab)       the simulator's tools
# `make package` builds them with CPack's DEB generator; Depends come from
# dpkg-shlibdeps, and the firmware's maintainer scripts, conffiles and system
# files are in packaging/.
option(AUTOCHROMA_INSTALL_SYSTEM_FILES
       "Install the systemd unit, udev rules, sysusers/tmpfiles entries and /etc/autochroma" ON)

set(_pkg ${CMAKE_CURRENT_LIST_DIR})
set(_maintainer "autochroma developers <autochroma@example.org>")

if(AUTOCHROMA_INSTALL_SYSTEM_FILES)
  # Absolute: these live outside the /usr prefix on every Debian system.
  install(FILES ${_pkg}/systemd/autochroma.service DESTINATION /lib/systemd/system
          COMPONENT firmware)
  install(FILES ${_pkg}/udev/60-autochroma.rules DESTINATION /lib/udev/rules.d COMPONENT firmware)
  install(FILES ${_pkg}/sysusers/autochroma.conf DESTINATION lib/sysusers.d COMPONENT firmware)
  install(FILES ${_pkg}/systemd/autochroma.tmpfiles DESTINATION lib/tmpfiles.d
          RENAME autochroma.conf COMPONENT firmware)
  # The default description and world are the repository's TurtleBot3 and
  # lab under a header saying what they are; signing is left commented out,
  # as the key is the robot's own to make.
  set(_etc ${PROJECT_BINARY_DIR}/packaging/etc)
  file(READ ${_pkg}/etc/robot.textproto.head _head)
  file(READ ${PROJECT_SOURCE_DIR}/robots/turtlebot3-pantilt.textproto _robot)
  # Its own leading comment is about the repository, not the package.
  string(REGEX REPLACE "^(#[^\n]*\n)+" "" _robot "${_robot}")
  set(_key "  key_file: \"/etc/autochroma/mavlink.key\"")
  string(FIND "${_robot}" "${_key}" _at)
  if(_at EQUAL -1)
    message(FATAL_ERROR "robots/turtlebot3-pantilt.textproto no longer sets ${_key}")
  endif()
  string(REPLACE "${_key}" "  # Signed commands: a 32-byte key (head -c 32 /dev/urandom), readable by
  # the autochroma group, and the same file for the ground station.
  # key_file: \"/etc/autochroma/mavlink.key\"" _robot "${_robot}")
  file(WRITE ${_etc}/robot.textproto "${_head}${_robot}")
  file(READ ${_pkg}/etc/world.textproto.head _head)
  file(READ ${PROJECT_SOURCE_DIR}/worlds/lab.textproto _world)
  file(WRITE ${_etc}/world.textproto "${_head}${_world}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${_pkg}/etc/robot.textproto.head ${_pkg}/etc/world.textproto.head
    ${PROJECT_SOURCE_DIR}/robots/turtlebot3-pantilt.textproto ${PROJECT_SOURCE_DIR}/worlds/lab.textproto)
  install(FILES ${_etc}/robot.textproto ${_etc}/world.textproto ${_pkg}/etc/params.txt
          DESTINATION /etc/autochroma COMPONENT firmware)
endif()

# Each package's /usr/share/doc: copyright, a Debian changelog, and the
# pages its users read first.
foreach(pair "firmware;autochroma" "gs;autochroma-gs" "lab;autochroma-lab")
  list(GET pair 0 component)
  list(GET pair 1 package)
  set(PKG ${package})
  set(VERSION ${AUTOCHROMA_DEB_VERSION})
  set(MAINTAINER ${_maintainer})
  set(_doc ${PROJECT_BINARY_DIR}/packaging/doc/${package})
  configure_file(${_pkg}/debian/changelog.in ${_doc}/changelog.Debian @ONLY)
  # -n: no name or time stamp in the header, so the package is reproducible.
  execute_process(COMMAND gzip -9nf ${_doc}/changelog.Debian RESULT_VARIABLE _gz)
  if(NOT _gz EQUAL 0)
    message(FATAL_ERROR "gzip of ${_doc}/changelog.Debian failed")
  endif()
  install(FILES ${_pkg}/debian/copyright ${_doc}/changelog.Debian.gz
          DESTINATION share/doc/${package} COMPONENT ${component})
endforeach()
install(FILES README.md docs/robot.md docs/state.md docs/packaging.md
        DESTINATION share/doc/autochroma COMPONENT firmware)
install(FILES docs/groundstation.md DESTINATION share/doc/autochroma-gs COMPONENT gs)
install(FILES docs/flash.md DESTINATION share/doc/autochroma-gs COMPONENT gs)
install(FILES docs/experiments.md docs/simulator.md DESTINATION share/doc/autochroma-lab
        COMPONENT lab)
# Manual pages, compressed as Debian installs them; lintian overrides with
# the reason for each (docs/packaging.md).
foreach(pair "firmware;autochroma" "gs;autochroma-gs" "gs;autochroma-flash" "lab;autochroma-lab"
        "lab;autochroma-sim")
  list(GET pair 0 component)
  list(GET pair 1 page)
  set(_man ${PROJECT_BINARY_DIR}/packaging/man/${page}.1)
  configure_file(${_pkg}/man/${page}.1 ${_man} COPYONLY)
  execute_process(COMMAND gzip -9nf ${_man} RESULT_VARIABLE _gz)
  if(NOT _gz EQUAL 0)
    message(FATAL_ERROR "gzip of ${_man} failed")
  endif()
  install(FILES ${_man}.gz DESTINATION share/man/man1 COMPONENT ${component})
endforeach()
foreach(pair "firmware;autochroma" "gs;autochroma-gs" "lab;autochroma-lab")
  list(GET pair 0 component)
  list(GET pair 1 package)
  install(FILES ${_pkg}/lintian/${package} DESTINATION share/lintian/overrides
          COMPONENT ${component})
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME autochroma)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${_maintainer})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL firmware gs)
if(TARGET autochroma-lab)
  list(APPEND CPACK_COMPONENTS_ALL lab)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE ${AUTOCHROMA_DEB_RELEASE})
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# A cross build packages for its target (CPack would ask the host's dpkg).
if(CMAKE_CROSSCOMPILING)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
    set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE arm64)
  elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
    set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE armhf)
  else()
    message(FATAL_ERROR "packaging: no Debian architecture for ${CMAKE_SYSTEM_PROCESSOR}")
  endif()
  # dpkg-shlibdeps finds the target's libraries in the sysroot, and the
  # packages that hold them in the sysroot's admin directory, which
  # scripts/build-packages names by DPKG_ADMINDIR (docs/cross.md).
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS
      "${CMAKE_SYSROOT}/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}"
      "${CMAKE_SYSROOT}/lib/${CMAKE_LIBRARY_ARCHITECTURE}")
endif()

set(CPACK_DEBIAN_FIRMWARE_PACKAGE_NAME autochroma)
set(CPACK_DEBIAN_FIRMWARE_PACKAGE_SECTION misc)
# systemd-sysusers and systemd-tmpfiles make the user and the state directory.
set(CPACK_DEBIAN_FIRMWARE_PACKAGE_DEPENDS "systemd")
set(CPACK_DEBIAN_FIRMWARE_PACKAGE_CONTROL_EXTRA
    "${_pkg}/debian/postinst;${_pkg}/debian/prerm;${_pkg}/debian/postrm;${_pkg}/debian/conffiles")
set(CPACK_COMPONENT_FIRMWARE_DESCRIPTION
    "robot firmware that learns the colours of its world, as a systemd service
autochroma runs on a mobile robot's controller: it plans where to walk to
see each colour of its world, models each as a 3-D Gaussian or histogram
chosen by a bootstrap KL goodness-of-fit test, and keeps what it learnt in
/var/lib/autochroma. The service starts on boot, is restarted by systemd's
watchdog when its loop hangs, and talks MAVLink v2 to autochroma-gs.

This package is the firmware without the simulator, for Dynamixel servos,
a Hokuyo SCIP 2.0 laser and a V4L2 camera named in /etc/autochroma.")

set(CPACK_DEBIAN_GS_PACKAGE_NAME autochroma-gs)
set(CPACK_DEBIAN_GS_PACKAGE_SECTION misc)
# autochroma-flash installs over ssh.
set(CPACK_DEBIAN_GS_PACKAGE_DEPENDS "openssh-client")
set(CPACK_COMPONENT_GS_DESCRIPTION
    "ground station for autochroma robots, and the tool that flashes them
autochroma-gs is a terminal console that decodes the robots' MAVLink v2
telemetry, shows their state, models and free-space maps, sends commands
and parameters, and records and replays .tlog files.

autochroma-flash installs an autochroma package on a robot over ssh,
checks that the service comes back with a heartbeat, and rolls back to
the previous version when it does not.")

set(CPACK_DEBIAN_LAB_PACKAGE_NAME autochroma-lab)
set(CPACK_DEBIAN_LAB_PACKAGE_SECTION science)
# The worlds and the OpenCV I/O plugin are the firmware package's.
set(CPACK_DEBIAN_LAB_PACKAGE_DEPENDS "autochroma (= ${AUTOCHROMA_DEB_VERSION})")
set(CPACK_COMPONENT_LAB_DESCRIPTION
    "simulator and research tools of autochroma
autochroma-lab reproduces the papers' experiments on the simulator:
Table 1 and 2 of planned colour learning, free-space learning from laser
labels, and the evaluation walks and plots. autochroma-sim is the firmware
with the simulator as its default robot, for runs on a laptop.")

include(CPack)
