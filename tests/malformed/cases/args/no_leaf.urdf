<?xml version="1.0"?>
<robot name="palm_only">
  <link name="palm"/>
</robot>
