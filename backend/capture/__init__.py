"""The station-side agent: cameras, trigger, disk spool and ordered replay to the inspection API."""
