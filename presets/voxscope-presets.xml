<?xml version="1.0" encoding="utf-8"?>
<!-- Voxscope's own transfer-function presets, in 3D Slicer's presets.xml form (contracts section
     5), embedded into the application at build time (src/ui/CMakeLists.txt) for the preset
     gallery of the transfer-function panel. Opacities are per voxel (contracts section 2).
     CT presets are in Hounsfield units and were designed on formats/metaimage/cthead-signed.mhd;
     MRI and micro-CT values have no physical unit, so those presets say
     voxscopeValues="fraction": x from 0 to 1 over the volume's transfer-function domain
     (designed on formats/metaimage/brainsmall.mha, head.raw, walnut16.raw). -->
<VolumeProperties>
  <VolumeProperty name="CT bone"
      scalarOpacity="10 -1024 0 140 0 300 0.12 700 0.45 3071 0.8"
      colorTransfer="20 -1024 0 0 0 140 0.55 0.25 0.15 300 0.85 0.68 0.48 700 0.96 0.92 0.84 3071 1 1 1"
      shade="1" ambient="0.2" diffuse="0.8" specular="0.3" specularPower="20"/>
  <VolumeProperty name="CT soft tissue"
      scalarOpacity="16 -1024 0 -200 0 -80 0.008 20 0.03 80 0.06 250 0.12 600 0.5 3071 0.7"
      colorTransfer="24 -1024 0 0 0 -200 0.55 0.35 0.2 -80 0.9 0.78 0.5 40 0.78 0.3 0.22 250 0.92 0.8 0.7 3071 1 1 1"
      shade="1" ambient="0.25" diffuse="0.8" specular="0.15" specularPower="10"/>
  <VolumeProperty name="CT lung"
      scalarOpacity="16 -1024 0 -950 0 -880 0.02 -600 0.05 -450 0 250 0 600 0.15 3071 0.3"
      colorTransfer="20 -1024 0 0 0 -950 0.8 0.45 0.4 -600 1 0.75 0.7 250 0.9 0.85 0.8 3071 1 1 1"
      shade="1" ambient="0.3" diffuse="0.7" specular="0.1" specularPower="10"/>
  <VolumeProperty name="MR default" voxscopeValues="fraction"
      scalarOpacity="12 0 0 0.12 0 0.25 0.01 0.45 0.04 0.7 0.15 1 0.4"
      colorTransfer="20 0 0 0 0 0.12 0.35 0.15 0.1 0.3 0.8 0.52 0.42 0.6 0.95 0.85 0.75 1 1 1 1"
      shade="1" ambient="0.25" diffuse="0.9" specular="0" specularPower="1"/>
  <VolumeProperty name="Micro-CT" voxscopeValues="fraction"
      scalarOpacity="10 0 0 0.2 0 0.3 0.01 0.5 0.1 0.8 0.5"
      colorTransfer="16 0 0 0 0 0.2 0.4 0.25 0.1 0.5 0.82 0.62 0.36 1 1 0.96 0.88"
      shade="1" ambient="0.2" diffuse="0.8" specular="0.25" specularPower="15"/>
</VolumeProperties>
