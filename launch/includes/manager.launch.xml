<!-- The nodelet manager that holds the whole pipeline: frames pass between nodelets as shared pointers. -->
<launch>
  <arg name="manager" doc="name of the nodelet manager"/>
  <arg name="num_worker_threads" default="4" doc="threads serving the nodelets' callbacks"/>
  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen" required="true">
    <param name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </node>
</launch>
