"""Registration of the environments with gymnasium under the namespace `tactus` (cheap: the
classes are imported by gymnasium only when an environment is made)."""
ENV_NAMES = ("TactileScrape-v0", "TactileScrapeWeights-v0", "InHandPose-v0")

_ENTRY_POINTS = {
    "TactileScrape-v0": "tactus.envs._scrape:TactileScrapeEnv",
    "TactileScrapeWeights-v0": "tactus.envs._weights:TactileScrapeWeightsEnv",
    "InHandPose-v0": "tactus.envs._inhand:InHandPoseEnv",
}


def register_all():
    """Registers every environment once; without gymnasium installed it does nothing (so that
    `import tactus` works without it)."""
    try:
        from gymnasium.envs.registration import register, registry
    except ImportError:
        return False
    for name in ENV_NAMES:
        env_id = "tactus/" + name
        if env_id not in registry:
            register(id=env_id, entry_point=_ENTRY_POINTS[name])
    return True
