<?xml version="1.0"?>
<!-- A scene that names a plugin folder, for the --no-plugin-path refusal. -->
<periporo dimension="2">
  <plugins path="/tmp/evil"><plugin name="elastic"/></plugins>
</periporo>
