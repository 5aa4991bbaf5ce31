"""FMI 2.0 export: modelDescription.xml, a C wrapper for Model Exchange and Co-Simulation, zip packaging."""
