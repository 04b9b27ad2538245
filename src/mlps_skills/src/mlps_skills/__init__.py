"""Python side of mlps_skills: a client for the skill action servers (mlps_skills.client)."""
