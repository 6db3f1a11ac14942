<?xml version="1.0" encoding="UTF-8"?>
<!-- The testbed: its window. It draws everything with the debug draw and Dear ImGui: no sprites, no sounds. -->
<settings>
  <game name="Tumble testbed" width="1280" height="720"/>
  <sprites>
  </sprites>
  <sounds>
  </sounds>
</settings>
