<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.augmap.augmap</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>BSD-3-Clause</project_license>
  <name>augmap</name>
  <summary>Real-time human-in-the-loop augmented 2D mapping</summary>
  <description>
    <p>
      augmap shows the occupancy grid a robot builds from LIDAR, wheel odometry and IMU
      with a Rao-Blackwellized particle filter, while the robot is mapping. The operator
      corrects the map on a tile grid: adds obstacles the LIDAR cannot see, such as low
      tables, high shelves and glass walls, deletes noise, ghosts and unwanted objects,
      and repairs skewed walls. The edits are folded back into the robot's map, so it
      keeps mapping over the corrected map and the edits survive every later update.
    </p>
    <p>Features:</p>
    <ul>
      <li>Simulated scenarios and replay of CARMEN laser logs</li>
      <li>Live editing while the robot moves, with undo and redo</li>
      <li>Edits kept in world coordinates as the map grows</li>
      <li>A headless command-line tool, augmap-cli, for batch mapping and merging</li>
    </ul>
  </description>
  <launchable type="desktop-id">augmap.desktop</launchable>
  <developer_name>augmap developers</developer_name>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <keywords>
    <keyword>SLAM</keyword>
    <keyword>occupancy grid</keyword>
    <keyword>LIDAR</keyword>
  </keywords>
  <provides>
    <binary>augmap</binary>
    <binary>augmap-cli</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
</component>
