<!-- A hand-written table-top for the scene-file tests (scenes/README.md conventions): a smaller table
     further left than SceneReplica's, a soup can and a box of the user's own. -->
<mujoco model="my_table">
  <worldbody>
    <body name="table" pos="0.75 0.05 0">
      <geom name="table/top" type="box" size="0.35 0.4 0.02" pos="0 0 0.73" rgba="0.4 0.4 0.45 1"/>
      <geom name="table/leg" type="box" size="0.03 0.03 0.355" pos="0 0 0.355" rgba="0.4 0.4 0.45 1"/>
      <geom name="table/planning_block" type="box" size="0.35 0.4 0.355" pos="0 0 0.355" group="3"/>
    </body>
    <body name="005_tomato_soup_can" pos="0.52 -0.12 0.8009">
      <freejoint name="005_tomato_soup_can"/>
      <geom name="005_tomato_soup_can/can" type="cylinder" size="0.0338 0.0509" mass="0.349" rgba="0.75 0.1 0.1 1"/>
    </body>
    <body name="my_box" pos="0.55 0.12 0.80" quat="0.9659258 0 0 0.258819">
      <freejoint name="my_box"/>
      <geom name="my_box/body" type="box" size="0.06 0.025 0.05" mass="0.3" rgba="0.2 0.5 0.8 1"/>
    </body>
  </worldbody>
</mujoco>
