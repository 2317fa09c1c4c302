"""Skinning weights (bbw, heat) and posing (forward kinematics, LBS, DQS)."""
