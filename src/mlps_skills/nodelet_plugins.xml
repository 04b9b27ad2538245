<library path="lib/libmlps_skills_nodelet">
  <class name="mlps_skills/SkillServerNodelet" type="mlps_skills::SkillServerNodelet" base_class_type="nodelet::Nodelet">
    <description>skill_server as a nodelet: the same parameters, actions and services (README.md);
      in one manager with mlps_sim/SimNodelet, lockstep steps pass by shared pointer.</description>
  </class>
</library>
