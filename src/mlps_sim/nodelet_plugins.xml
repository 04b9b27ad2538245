<library path="lib/libmlps_sim_nodelet">
  <class name="mlps_sim/SimNodelet" type="mlps_sim::SimNodelet" base_class_type="nodelet::Nodelet">
    <description>sim_node as a nodelet: the same parameters, topics and services (README.md);
      in one manager with its peers, messages pass by shared pointer.</description>
  </class>
</library>
